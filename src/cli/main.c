/* main.c: the olesim command-line front end (docs/commands.md, docs/olesim.1): the command
 * chosen by its name, one file per command (cmd_*.c), each command's --help (help.c).  The
 * command line is the only part of olesim that prints to the terminal or exits; exit codes
 * 0 ok, 1 validation failed, 2 bad input, 3 numerical failure, 4 I/O error. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cblas.h>
#include "olesim.h"
#include "cli/cli.h"

int main(int argc, char **argv)
{
    /* one BLAS thread unless asked otherwise: the machine is shared (sweep -j N runs processes
     * side by side) and the eigen-solve's Lanczos products are too small to gain from threads
     * (1800 modes: 6.1 s CPU with OpenBLAS' default threads, 3.9 s with one, measured) */
    if (!getenv("OPENBLAS_NUM_THREADS")) openblas_set_num_threads(1);
    ole_cli_heap_policy();   /* freed memory kept, the heap on huge pages (heap.c) */
    if (argc < 2) { fprintf(stderr, "olesim: a command is needed\n\n"); ole_cli_print_help(stderr); return OLE_EINPUT; }
    const char *c = argv[1];
    int help = 0;
    for (int i = 2; i < argc; i++) help |= !strcmp(argv[i], "--help") || !strcmp(argv[i], "-h");
    if (help && ole_cli_print_cmd_help(c)) return 0;
    if (!strcmp(c, "--help") || !strcmp(c, "-h") || help) { ole_cli_print_help(stdout); return 0; }
    if (!strcmp(c, "--version")) { printf("olesim %s\n", OLESIM_VERSION); return 0; }
    if (!strcmp(c, "run")) return ole_cmd_run(argc, argv);
    if (!strcmp(c, "validate")) return ole_cmd_validate(argc, argv);
    if (!strcmp(c, "static")) return ole_cmd_static(argc, argv);
    if (!strcmp(c, "modes")) return ole_cmd_modes(argc, argv);
    if (!strcmp(c, "elasticity")) return ole_cmd_elasticity(argc, argv);
    if (!strcmp(c, "info")) return ole_cmd_info(argc, argv);
    if (!strcmp(c, "check")) return ole_cmd_check(argc, argv);
    if (!strcmp(c, "sweep")) return ole_cmd_sweep(argc, argv);
    if (!strcmp(c, "montecarlo")) return ole_cmd_montecarlo(argc, argv);
    if (!strcmp(c, "compare")) return ole_cmd_compare(argc, argv);
    if (!strcmp(c, "rainflow")) return ole_cmd_rainflow(argc, argv);
    return ole_cli_usage("unknown command '%s'", c);
}
