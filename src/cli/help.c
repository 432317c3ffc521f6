/* help.c: the commands: one entry per command with its synopsis lines, its options' help as
 * docs/olesim.1 gives them (tests/docs.sh checks that every synopsis line and option is in the
 * man page) and the options it accepts (args.c refuses the others; tests/options.sh checks the
 * lists against the help).  olesim --help and olesim CMD --help. */
#include <stdio.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"

/* the options accepted, by group ("NAME VALUE" for an option that takes a value) */
#define A_RUNOPTS    "--set KEY=VALUE", "--integrator NAME", "--rtol R", "--atol M"
#define A_MODAL      "--reduction NAME", "--modes N", "--fmax HZ", "--static-correction STEP_M", "--no-static-correction", \
                     "--modes-cache DIR", "--no-modes-cache", "--modes-cache-max SIZE"
static const char *const ACCEPT_RUN[] = { "--speed KMH", A_RUNOPTS, A_MODAL, "--out DIR", "--json", "--snapshot X",
                                          "--all-forces", "--pantographs N", "--ideal", "--summary-only", "--allow-short-window",
                                          "--quiet", "--no-plots", NULL };
static const char *const ACCEPT_VALIDATE[] = { "--json FILE", A_RUNOPTS, A_MODAL, "--allow-short-window", "--quiet", "--no-plots", NULL };
static const char *const ACCEPT_STATIC[] = { "--csv FILE", "--set KEY=VALUE", NULL };
static const char *const ACCEPT_MODES[] = { "--count N", "--fmax HZ", "--csv FILE", "--set KEY=VALUE", NULL };
static const char *const ACCEPT_ELASTICITY[] = { "--span K", "--force N", "--wire NAME", "--csv FILE", "--set KEY=VALUE", NULL };
static const char *const ACCEPT_SET[] = { "--set KEY=VALUE", NULL };
static const char *const ACCEPT_OWN[] = { NULL };   /* sweep, montecarlo, compare, rainflow: their own parsers */

typedef ole_cli_cmd cmd_help;

#define O_SET        "  --set KEY=VALUE       override a model-file field (dotted path; repeatable)\n"
#define O_INTEGRATOR "  --integrator NAME     ida, newmark or cvode (cvode: modal and cms only); default simulation.integrator\n"
#define O_TOL        "  --rtol R, --atol M    IDA / CVODE tolerances; default simulation.rtol, simulation.atol_m\n"
#define O_MODAL      "  --reduction modal     modal reduction (default none), with --modes N or --fmax HZ\n" \
                     "  --reduction cms       component modes per span (Craig-Bampton), with --fmax HZ\n" \
                     "  --modes N             the N lowest modes\n" \
                     "  --fmax HZ             modal: every mode up to HZ; cms: each span's fixed-interface modes up to HZ\n" \
                     "  --static-correction STEP_M  also a contact-wire correction vector every STEP_M m (default 0: none)\n" \
                     "  --no-static-correction      the modes alone (no dropper correction vectors)\n" \
                     "  --modes-cache DIR     modal, cms: where the basis is cached (default .modes/ beside the output folder)\n" \
                     "  --no-modes-cache      modal, cms: compute the basis, neither read nor write the cache\n" \
                     "  --modes-cache-max SIZE  modal, cms: the cache's size limit, least recently used entries removed beyond it\n" \
                     "                        (bytes, or with K, M, G, T; 0: none; default $OLESIM_MODES_CACHE_MAX, else 4G)\n"
#define O_QUIET      "  --quiet               no summary line, no progress, no warnings on stderr\n"
#define O_NOPLOTS    "  --no-plots            do not call scripts/plot-run.sh\n"
#define O_SHORTWIN   "  --allow-short-window  accept a window the run does not cover whole (statistics over the part covered)\n"

static const cmd_help COMMANDS[] = {
    { "run",
      "  olesim run MODEL [--speed KMH] [--set KEY=VALUE]... [--integrator ida|newmark|cvode] [--out DIR]\n"
      "                   [--rtol R] [--atol M] [--snapshot X[,X...]] [--allow-short-window] [--all-forces] [--quiet] [--json]\n"
      "                   [--no-plots] [--pantographs N] [--ideal] [--summary-only]\n"
      "  olesim run MODEL --reduction modal (--modes N | --fmax HZ) [--static-correction STEP_M | --no-static-correction] ...\n"
      "  olesim run MODEL --reduction cms --fmax HZ [--no-static-correction] ...\n"
      "  olesim run ROUTE [--speed KMH] [--set KEY=VALUE]... [--integrator newmark|ida] [--out DIR] [--rtol R] [--atol M]\n"
      "                   [--pantographs N] [--quiet] [--json] [--no-plots]\n"
      "  olesim run ROUTE --reduction cms --fmax HZ --integrator newmark ...\n",
      "  --speed KMH           train speed (default simulation.speed_kmh)\n"
      O_SET O_INTEGRATOR O_TOL O_MODAL
      "  --out DIR             output folder (default out/MODEL-SPEEDkmh, MODEL the file's base name)\n"
      "  --json                print summary.json on stdout as well\n"
      "  --snapshot X[,X...]   wire shapes around the leading pantograph when it reaches each X (m):\n"
      "                        snapshots.csv and its plot (at most 16 positions)\n"
      "  --all-forces          line_forces.csv for every dropper and mast (default: those inside the window)\n"
      "  --pantographs N       run with the first N of the file's pantographs (default all)\n"
      "  --ideal               the ideal line: without catenary.random_geometry and the pantographs' base motion\n"
      "  --summary-only        write summary.json alone (a Monte Carlo sample's folder)\n"
      "  ROUTE                 a route file (top-level route:): its tension sections integrated as the train\n"
      "                        reaches them, Newmark or IDA (or Newmark on component modes), the route's output folder\n"
      "                        (docs/commands.md)\n"
      O_SHORTWIN O_QUIET O_NOPLOTS,
      ACCEPT_RUN, 1 },
    { "validate",
      "  olesim validate [CASE ...] [--json FILE] [--set KEY=VALUE]... [--integrator ida|newmark|cvode]\n"
      "                   [--rtol R] [--atol M] [--allow-short-window] [--quiet] [--no-plots]\n"
      "  olesim validate [CASE ...] --reduction modal (--modes N | --fmax HZ) ...\n"
      "  olesim validate [CASE ...] --reduction cms --fmax HZ ...\n",
      "  CASE                  a validation case file (default every validation/en50318/*.yaml);\n"
      "                        each runs into out/NAME/, NAME the case's name\n"
      "  --json FILE           write the table as JSON to FILE\n"
      O_SET O_INTEGRATOR O_TOL O_MODAL O_SHORTWIN O_QUIET O_NOPLOTS,
      ACCEPT_VALIDATE, 0 },
    { "static",
      "  olesim static MODEL [--csv FILE] [--set KEY=VALUE]...\n",
      "  --csv FILE            write the static wire heights (wire,x_m,height_m) to FILE\n"
      O_SET,
      ACCEPT_STATIC, 1 },
    { "modes",
      "  olesim modes MODEL [--count N | --fmax HZ] [--csv FILE] [--set KEY=VALUE]...\n",
      "  --count N             the N lowest natural frequencies (default 10)\n"
      "  --fmax HZ             every natural frequency up to HZ\n"
      "  --csv FILE            write mode,frequency_hz to FILE\n"
      O_SET,
      ACCEPT_MODES, 1 },
    { "elasticity",
      "  olesim elasticity MODEL [--span K] [--force N] [--wire NAME] [--csv FILE] [--set KEY=VALUE]...\n",
      "  --span K              the span, counted from 1 (default the middle one, (spans + 1) / 2)\n"
      "  --force N             the static upward force, N (default 100)\n"
      "  --wire NAME           the elasticity of that wire (catenary.wires[].name, or messenger), where it runs;\n"
      "                        default the contact wire (twin contact wires: the force shared, their mean uplift)\n"
      "  --csv FILE            write x_m,elasticity_mm_N every 0.5 m to FILE\n"
      O_SET,
      ACCEPT_ELASTICITY, 1 },
    { "info",
      "  olesim info MODEL [--set KEY=VALUE]...\n",
      O_SET,
      ACCEPT_SET, 1 },
    { "check",
      "  olesim check MODEL [--set KEY=VALUE]...\n",
      "  --set KEY=VALUE       override a model-file field (dotted path; repeatable;\n"
      "                        route.sections.K.catenary... for section K of a route, counted from 0)\n",
      ACCEPT_SET, 1 },
    { "sweep",
      "  olesim sweep MODEL --vary KEY=FROM:TO:STEP|KEY=v1,v2,... [--vary ...] [--cases FILE.csv] [-j N]\n"
      "                   [--out DIR] [--set KEY=VALUE]... [--integrator ida] [--list] [--quiet]\n"
      "                   [--samples N [--seed S] [--full-outputs]] [--slurm [--partition P] [--time T] [--mem MB]]\n"
      "  olesim sweep --collect DIR\n",
      "  --vary KEY=FROM:TO:STEP, --vary KEY=v1,v2,...  the values of one model key; several make a grid\n"
      "  --cases FILE.csv      the cases as a table: a header of keys, one case per row\n"
      "  -j N, --jobs N        cases run at the same time (default the CPUs online)\n"
      "  --out DIR             the sweep folder (default out/sweep-MODEL)\n"
      "  --list                print one self-contained shell command per case, run nothing\n"
      "  --collect DIR         gather DIR/case-*/ into DIR/results.csv (and bands.csv with --samples)\n"
      "  --samples N           at every case the ideal line and N samples of the model's random inputs (seeds S + i):\n"
      "                        bands.csv (p5, p50, p95 of every statistic) and its plot against the first varied key\n"
      "  --seed S              the first sample's seed (default 1)\n"
      "  --full-outputs        samples write every file (default summary.json alone)\n"
      "  --slurm               write DIR/slurm.sh, a Slurm array job of the cases not done (DIR/commands.txt)\n"
      "  --partition P, --time T, --mem MB  its partition, time limit per task and memory per case\n"
      "                        (default memory: the model's estimate)\n"
      "  --speed KMH, --set KEY=VALUE, --integrator NAME, --reduction modal, --modes N, --fmax HZ,\n"
      "  --rtol R, --atol M, --no-static-correction, --static-correction STEP_M, --modes-cache DIR,\n"
      "  --no-modes-cache, --modes-cache-max SIZE, --snapshot X[,X...], --all-forces, --pantographs N,\n"
      "  --ideal, --allow-short-window  passed to every case's run\n"
      "                        (every option of run but --out, --json, --quiet, --no-plots and --summary-only)\n"
      "  --no-plots            with --samples: no band plot\n"
      "  --quiet               no progress lines\n",
      ACCEPT_OWN, 1 },
    { "montecarlo",
      "  olesim montecarlo MODEL --samples N [--seed S] [-j N] [--out DIR] [--set KEY=VALUE]... [--integrator NAME]\n"
      "                   [--speed KMH] [--case CASE.yaml] [--list | --slurm [--partition P] [--time T] [--mem MB]]\n"
      "                   [--full-outputs] [--no-plots] [--quiet]\n"
      "  olesim montecarlo --collect DIR\n",
      "  --samples N           the number of samples; sample i sets every seed of the model to S + i\n"
      "  --seed S              the first sample's seed (default 1)\n"
      "  -j N, --jobs N        samples run at the same time (default the CPUs online)\n"
      "  --out DIR             the folder (default out/montecarlo-MODEL)\n"
      "  --case CASE.yaml      a validation case: its speed and overrides for every sample, the share of samples\n"
      "                        inside each band and inside all (the pass probability, 95 % Wilson interval)\n"
      "  --list                print one self-contained shell command per sample not done, run nothing\n"
      "  --slurm               write DIR/slurm.sh, a Slurm array job of the samples not done (DIR/commands.txt)\n"
      "  --partition P, --time T, --mem MB  its partition, time limit per task and memory per sample\n"
      "                        (default memory: the model's estimate)\n"
      "  --collect DIR         gather DIR/sample-*/ and DIR/ideal/ into results.csv, summary.json and the plots\n"
      "  --full-outputs        samples write every file (default summary.json alone)\n"
      "  --speed KMH, --set KEY=VALUE, --integrator NAME, --reduction modal, --modes N, --fmax HZ,\n"
      "  --rtol R, --atol M, --no-static-correction, --static-correction STEP_M, --modes-cache DIR,\n"
      "  --no-modes-cache, --modes-cache-max SIZE, --snapshot X[,X...], --all-forces, --pantographs N,\n"
      "  --allow-short-window  passed to every sample's run\n"
      "                        (every option of run but --out, --json, --no-plots, --summary-only and --ideal)\n"
      "  --no-plots            no histograms.png, running_mean.png\n"
      "  --quiet               no progress lines\n",
      ACCEPT_OWN, 1 },
    { "compare",
      "  olesim compare MODEL [--speed KMH] --modes N1,N2,... [--integrator ida|cvode|newmark] [--out DIR]\n"
      "                   [--rtol R] [--atol M] [--set KEY=VALUE]... [--shared-basis] [--no-plots] [--quiet]\n"
      "                   [--static-correction STEP_M | --no-static-correction]\n"
      "  olesim compare MODEL [--modes N1,N2,...] --reduction cms --fmax F1,F2,... [options]\n",
      "  --modes N1,N2,...     the numbers of modes to compare with the full model (up to 64)\n"
      "  --reduction cms       also component-mode rows, one per --fmax value\n"
      "  --fmax F1,F2,...      with --reduction cms: each span's fixed-interface modes up to F Hz (up to 64)\n"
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
      "removed after), eigen from the cache (the next run of that N), integration with Newmark and IDA\n",
      ACCEPT_OWN, 1 },
    { "rainflow",
      "  olesim rainflow FILE.csv --column NAME\n",
      "  --column NAME         the CSV column to count (header name)\n"
      "                        prints range,mean,count (ASTM E1049-85; 0.5 for a half cycle) in closing order\n",
      ACCEPT_OWN, 1 },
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

const ole_cli_cmd *ole_cli_command(const char *name)
{
    for (int i = 0; i < N_COMMANDS; i++)
        if (!strcmp(COMMANDS[i].name, name)) return &COMMANDS[i];
    return NULL;
}

int ole_cli_takes(const char *cmd, const char *o)
{
    const ole_cli_cmd *c = ole_cli_command(cmd);
    size_t n = strlen(o);
    for (int k = 0; c && c->accepts[k]; k++)
        if (!strncmp(c->accepts[k], o, n) && (c->accepts[k][n] == ' ' || !c->accepts[k][n])) return c->accepts[k][n] == ' ';
    return -1;
}

int ole_cli_run_passes(const char *o, const char *const *kept)
{
    for (int k = 0; kept[k]; k++)
        if (!strcmp(o, kept[k])) return -1;
    return ole_cli_takes("run", o);
}

/* o is an option of some command: in an accepted list or in the list that starts a line of some
 * command's options help ("  --partition P, --time T, --mem MB  its ...": sweep's --vary,
 * compare's --shared-basis, rainflow's --column) */
int ole_cli_option_of_any(const char *o)
{
    size_t n = strlen(o);
    for (int i = 0; i < N_COMMANDS; i++) {
        if (ole_cli_takes(COMMANDS[i].name, o) >= 0) return 1;
        for (const char *l = COMMANDS[i].options; l && *l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : "") {
            while (*l == ' ') l++;
            size_t len = strcspn(l, "\n"), list = len;   /* the list ends at two spaces */
            for (size_t k = 0; k + 1 < len; k++) if (l[k] == ' ' && l[k + 1] == ' ') { list = k; break; }
            for (size_t k = 0; k < list && l[k] == '-'; ) {   /* each "--opt [VALUE]" of "--a X, --b Y" */
                if (!strncmp(l + k, o, n) && (k + n == list || l[k + n] == ' ' || l[k + n] == ',')) return 1;
                const char *c = strstr(l + k, ", ");
                if (!c || (size_t)(c - l) >= list) break;
                k = (size_t)(c - l) + 2;
            }
        }
    }
    return 0;
}
