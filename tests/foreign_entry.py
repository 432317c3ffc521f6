#!/usr/bin/env python3
# foreign_entry.py FILE WORDS: rewrite a basis-cache entry's header as a machine of the other byte
# order writes it: 32 bytes of text, then WORDS 64-bit integers (swapped), then the FNV-1a checksum
# of the bytes before it (recomputed, stored swapped).  tests/outputs.sh (modal entries, 10 words)
# and tests/modes_cache.sh (component entries, 36 words) use it.
import struct
import sys

path, words = sys.argv[1], int(sys.argv[2])
end = 32 + 8 * words
with open(path, "r+b") as f:
    h = bytearray(f.read(end + 8))
    for w in range(words):
        v, = struct.unpack_from("<Q", h, 32 + 8 * w)
        struct.pack_into(">Q", h, 32 + 8 * w, v)
    s = 0xcbf29ce484222325
    for b in h[:end]:
        s = ((s ^ b) * 0x100000001b3) & 0xffffffffffffffff
    struct.pack_into(">Q", h, end, s)
    f.seek(0)
    f.write(h)
