/* sweep.h: the `olesim sweep` command (src/cli/sweep.c): a parameter study run as
 * one `olesim run` process per case.  Like main.c, a command-line module: it
 * prints to the terminal and returns an exit code (docs/commands.md). */
#ifndef OLE_SWEEP_H
#define OLE_SWEEP_H

/* argv as main's: argv[1] == "sweep".  Returns the exit code: 0 every case ok,
 * 1 some case failed (see results.csv), 2 bad command line, 4 I/O error,
 * 130 interrupted (results.csv holds the cases finished so far). */
int ole_cmd_sweep(int argc, char **argv);

#endif
