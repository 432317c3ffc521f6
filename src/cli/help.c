/* help.c: olesim --help and olesim CMD --help: one entry per command, its synopsis lines and
 * its options as docs/olesim.1 gives them (tests/docs.sh checks that every synopsis line and
 * option is in the man page). */
#include <stdio.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"

typedef struct { const char *name, *synopsis, *options; } cmd_help;

#define O_SET        "  --set KEY=VALUE       override a model-file field (dotted path; repeatable)\n"
#define O_INTEGRATOR "  --integrator NAME     ida, newmark or cvode (cvode: modal only); default simulation.integrator\n"
#define O_TOL        "  --rtol R, --atol M    IDA / CVODE tolerances; default simulation.rtol, simulation.atol_m\n"
#define O_MODAL      "  --reduction modal     modal reduction (default none), with --modes N or --fmax HZ\n" \
                     "  --modes N             the N lowest modes\n" \
                     "  --fmax HZ             every mode up to HZ\n" \
                     "  --static-correction STEP_M  also a contact-wire correction vector every STEP_M m (default 0: none)\n" \
                     "  --no-static-correction      the modes alone (no dropper correction vectors)\n" \
                     "  --modes-cache DIR     modal: where the basis is cached (default .modes/ beside the output folder)\n" \
                     "  --no-modes-cache      modal: compute the basis, neither read nor write the cache\n"
#define O_QUIET      "  --quiet               no summary line, no progress, no warnings on stderr\n"
#define O_NOPLOTS    "  --no-plots            do not call scripts/plot-run.sh\n"
#define O_SHORTWIN   "  --allow-short-window  accept a window the run does not cover whole (statistics over the part covered)\n"

static const cmd_help COMMANDS[] = {
    { "run",
      "  olesim run MODEL [--speed KMH] [--set KEY=VALUE]... [--integrator ida|newmark|cvode] [--out DIR]\n"
      "                   [--rtol R] [--atol M] [--snapshot X[,X...]] [--allow-short-window] [--all-forces] [--quiet] [--json]\n"
      "                   [--no-plots] [--pantographs N]\n"
      "  olesim run MODEL --reduction modal (--modes N | --fmax HZ) [--static-correction STEP_M | --no-static-correction] ...\n"
      "  olesim run ROUTE [--speed KMH] [--set KEY=VALUE]... [--integrator newmark|ida] [--out DIR] [--rtol R] [--atol M]\n"
      "                   [--pantographs N] [--quiet] [--json] [--no-plots]\n",
      "  --speed KMH           train speed (default simulation.speed_kmh)\n"
      O_SET O_INTEGRATOR O_TOL O_MODAL
      "  --out DIR             output folder (default out/MODEL-SPEEDkmh, MODEL the file's base name)\n"
      "  --json                print summary.json on stdout as well\n"
      "  --snapshot X[,X...]   wire shapes around the leading pantograph when it reaches each X (m):\n"
      "                        snapshots.csv and its plot (at most 16 positions)\n"
      "  --all-forces          line_forces.csv for every dropper and mast (default: those inside the window)\n"
      "  --pantographs N       run with the first N of the file's pantographs (default all)\n"
      "  ROUTE                 a route file (top-level route:): its tension sections integrated as the train\n"
      "                        reaches them, Newmark or IDA, the route's output folder (docs/commands.md)\n"
      O_SHORTWIN O_QUIET O_NOPLOTS },
    { "validate",
      "  olesim validate [CASE ...] [--json FILE] [--set KEY=VALUE]... [--integrator ida|newmark|cvode]\n"
      "                   [--rtol R] [--atol M] [--allow-short-window] [--quiet] [--no-plots]\n"
      "  olesim validate [CASE ...] --reduction modal (--modes N | --fmax HZ) ...\n",
      "  CASE                  a validation case file (default every validation/en50318/*.yaml);\n"
      "                        each runs into out/NAME/, NAME the case's name\n"
      "  --json FILE           write the table as JSON to FILE\n"
      O_SET O_INTEGRATOR O_TOL O_MODAL O_SHORTWIN O_QUIET O_NOPLOTS },
    { "static",
      "  olesim static MODEL [--csv FILE] [--set KEY=VALUE]...\n",
      "  --csv FILE            write the static wire heights (wire,x_m,height_m) to FILE\n"
      O_SET },
    { "modes",
      "  olesim modes MODEL [--count N | --fmax HZ] [--csv FILE] [--set KEY=VALUE]...\n",
      "  --count N             the N lowest natural frequencies (default 10)\n"
      "  --fmax HZ             every natural frequency up to HZ\n"
      "  --csv FILE            write mode,frequency_hz to FILE\n"
      O_SET },
    { "elasticity",
      "  olesim elasticity MODEL [--span K] [--force N] [--wire NAME] [--csv FILE] [--set KEY=VALUE]...\n",
      "  --span K              the span, counted from 1 (default the middle one, (spans + 1) / 2)\n"
      "  --force N             the static upward force, N (default 100)\n"
      "  --wire NAME           the elasticity of that wire (catenary.wires[].name, or messenger), where it runs;\n"
      "                        default the contact wire (twin contact wires: the force shared, their mean uplift)\n"
      "  --csv FILE            write x_m,elasticity_mm_N every 0.5 m to FILE\n"
      O_SET },
    { "info",
      "  olesim info MODEL [--set KEY=VALUE]...\n",
      O_SET },
    { "check",
      "  olesim check MODEL [--set KEY=VALUE]...\n",
      "  --set KEY=VALUE       override a model-file field (dotted path; repeatable;\n"
      "                        route.sections.K.catenary... for section K of a route, counted from 0)\n" },
    { "sweep",
      "  olesim sweep MODEL --vary KEY=FROM:TO:STEP|KEY=v1,v2,... [--vary ...] [--cases FILE.csv] [-j N]\n"
      "                   [--out DIR] [--set KEY=VALUE]... [--integrator ida] [--list] [--quiet]\n"
      "  olesim sweep --collect DIR\n",
      "  --vary KEY=FROM:TO:STEP, --vary KEY=v1,v2,...  the values of one model key; several make a grid\n"
      "  --cases FILE.csv      the cases as a table: a header of keys, one case per row\n"
      "  -j N, --jobs N        cases run at the same time (default the CPUs online)\n"
      "  --out DIR             the sweep folder (default out/sweep-MODEL)\n"
      "  --list                print one self-contained shell command per case, run nothing\n"
      "  --collect DIR         gather DIR/case-*/ into DIR/results.csv\n"
      "  --speed KMH, --set KEY=VALUE, --integrator NAME, --reduction modal, --modes N, --fmax HZ,\n"
      "  --rtol R, --atol M, --no-static-correction, --modes-cache DIR, --no-modes-cache,\n"
      "  --allow-short-window  passed to every case's run\n"
      "  --quiet               no progress lines\n" },
    { "compare",
      "  olesim compare MODEL [--speed KMH] --modes N1,N2,... [--integrator ida|cvode|newmark] [--out DIR]\n"
      "                   [--rtol R] [--atol M] [--set KEY=VALUE]... [--shared-basis] [--no-plots] [--quiet]\n"
      "                   [--static-correction STEP_M | --no-static-correction]\n",
      "  --modes N1,N2,...     the numbers of modes to compare with the full model (up to 64)\n"
      "  --speed KMH           train speed (default simulation.speed_kmh)\n"
      O_INTEGRATOR O_TOL O_SET
      "                        (the statistics are the chosen integrator's; the full model and every N\n"
      "                        also run with the other of Newmark and IDA for the wall-time columns)\n"
      "  --out DIR             output folder (default out/compare-MODEL-SPEEDkmh)\n"
      "  --shared-basis        one eigen-solve for the largest N, reused for the others\n"
      "  --static-correction STEP_M, --no-static-correction  as for run\n"
      "  --no-plots            no compare.png / compare.svg\n"
      "  --quiet               no progress lines\n"
      "wall-time columns: eigen first time (basis computed, stored in a private cache DIR/.modes-*,\n"
      "removed after), eigen from the cache (the next run of that N), integration with Newmark and IDA\n" },
    { "rainflow",
      "  olesim rainflow FILE.csv --column NAME\n",
      "  --column NAME         the CSV column to count (header name)\n"
      "                        prints range,mean,count (ASTM E1049-85; 0.5 for a half cycle) in closing order\n" },
};
#define N_COMMANDS ((int)(sizeof COMMANDS / sizeof COMMANDS[0]))

static const char *HELP_HEAD = "olesim " OLESIM_VERSION ": pantograph - overhead contact line dynamic interaction\n";
static const char *HELP_TAIL =
    "  olesim CMD --help | olesim --help | olesim --version\n"
    "exit codes: 0 ok, 1 validation failed, 2 bad input, 3 numerical failure, 4 I/O error\n"
    "manual: man olesim (docs/olesim.1); references: docs/commands.md, docs/model-file.md\n";

void ole_cli_print_help(FILE *f)
{
    fprintf(f, "%susage:\n", HELP_HEAD);
    for (int i = 0; i < N_COMMANDS; i++) fputs(COMMANDS[i].synopsis, f);
    fputs(HELP_TAIL, f);
}

/* olesim CMD --help; 0 when CMD is not a command */
int ole_cli_print_cmd_help(const char *name)
{
    for (int i = 0; i < N_COMMANDS; i++)
        if (!strcmp(COMMANDS[i].name, name)) {
            printf("%susage:\n%soptions:\n%s", HELP_HEAD, COMMANDS[i].synopsis, COMMANDS[i].options);
            fputs("exit codes: 0 ok, 1 validation failed, 2 bad input, 3 numerical failure, 4 I/O error\n", stdout);
            return 1;
        }
    return 0;
}
