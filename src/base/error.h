/* error.h: the library's error convention.  A function that fails returns a
 * nonzero OLE_E* status (olesim.h) and writes one line into the caller's
 * buffer (err, errlen) naming what failed and where; it never prints or exits. */
#ifndef OLE_ERROR_H
#define OLE_ERROR_H
#include <stdio.h>

#define OLE_ERR(err, errlen, ...) ((void)snprintf((err), (errlen), __VA_ARGS__))

#endif
