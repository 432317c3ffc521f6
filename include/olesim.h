/* olesim.h: public API of olesim, the overhead-line (catenary) and pantograph
 * dynamic-interaction simulator.  Pipeline: model file (YAML) -> description
 * (ole_desc, validated) -> compiled model (ole_model, immutable: FE mesh,
 * static equilibrium, sparse M/K/C) -> run (ole_run, mutable) -> statistics
 * (EN 50318:2002 clause definitions, see docs/en50318-2002.md) -> output folder.
 * SI units throughout; names carry units where it helps.  Library functions
 * return 0 on success and a nonzero OLE_E* code with a message in a caller
 * buffer; only src/cli/main.c prints to the terminal or exits. */
/* Ownership: who allocates, who frees.
 *  - ole_yaml_load / ole_yaml_parse_string return a tree the caller frees with ole_yaml_free.
 *  - ole_desc_load / ole_desc_from_yaml fill a caller's ole_desc (its arrays: spans, masses,
 *    irregularities, allocated by the library); the caller frees them with ole_desc_free
 *    (after a failure the library has freed them already; freeing again is harmless).  Edit fields of an ole_desc freely before compiling; arrays you replace
 *    must come from malloc (ole_desc_free frees them).
 *  - ole_model_compile allocates *out (it copies the description: free the caller's ole_desc
 *    whenever you like); free it with ole_model_free.  A compiled model is never modified.
 *  - ole_simulate fills a caller's ole_results (arrays allocated by the library, also on
 *    failure); free them with ole_results_free.  ole_modes_compute: ole_modes_free.
 *    ole_case_load: ole_case_free.  Every *_free accepts what a failed call left (or zeros).
 *  - Pointers in ole_run_opts (modes, callbacks) stay the caller's and must outlive the run.
 * Thread safety: every function works on the objects it is given and on no global state, so
 * runs may proceed in several threads at once, each with its own ole_desc / ole_model /
 * ole_results (tests/test_threads.c; ole_simulate takes the model const, but sharing one
 * ole_model between threads is not tested).  Inside the library FFTW's planner and ARPACK (whose
 * Fortran code keeps SAVE'd state) are each behind a mutex, so eigen-solves take turns; the
 * SUNDIALS context is per run; the floating-point mode changed during a run (flush to zero)
 * is the calling thread's and is restored.  Results are the same in threads as in one
 * thread, to rounding where a modal run's dense products use OpenBLAS's own threads (bit
 * for bit with OPENBLAS_NUM_THREADS=1).  Callbacks (progress, newmark_step_fn) run in the
 * thread that called ole_simulate.  Not thread safe: two threads on one ole_desc or
 * ole_results at once.
 * Messages: the library never prints or exits (SUNDIALS' error printing is switched off);
 * failures come back as OLE_E* with a message in err.  ole_write_summary_json writes only to
 * the FILE it is given. */
#ifndef OLESIM_H
#define OLESIM_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define OLESIM_VERSION "0.1.0"

/* status / exit codes (docs/commands.md) */
enum { OLE_OK = 0, OLE_EVALID = 1, OLE_EINPUT = 2, OLE_ENUM = 3, OLE_EIO = 4 };

#define OLE_ERRLEN 512
#define OLE_PI 3.14159265358979323846

/* ---------------------------------------------------------------- YAML tree */
/* A YAML document as a tree with source positions; used for model files,
 * validation cases and --set overrides (src/input/yaml_tree.c). */
typedef enum { OLE_YSCALAR, OLE_YSEQ, OLE_YMAP } ole_ykind;
typedef struct ole_ynode {
    ole_ykind kind;
    int line;                 /* 1-based source line */
    char *scalar;             /* OLE_YSCALAR: the text */
    int n;                    /* number of items (map entries / seq items) */
    char **keys;              /* OLE_YMAP: n keys */
    int *key_lines;           /* OLE_YMAP: source line of each key (0: from --set) */
    struct ole_ynode **items; /* n children */
    int used;                 /* set when a consumer read the node */
} ole_ynode;

ole_ynode *ole_yaml_load(const char *path, char *err, size_t errlen);
ole_ynode *ole_yaml_parse_string(const char *text, const char *name, char *err, size_t errlen);
void ole_yaml_free(ole_ynode *root);
/* KEY=VALUE: dotted path (sequence items by index, e.g. catenary.spans.0.length_m);
 * the value is parsed as YAML (scalar or flow sequence). Creates missing map keys. */
int ole_yaml_set(ole_ynode *root, const char *assignment, char *err, size_t errlen);
const ole_ynode *ole_ymap_get(const ole_ynode *map, const char *key);
/* 0 and *v when n is a scalar that is a whole finite number, else -1 */
int ole_ynumber(const ole_ynode *n, double *v);
/* "PATH:LINE: FIELD: WHAT" (the node's line, 1 without a node) into err; returns OLE_EINPUT */
int ole_ybad(char *err, size_t errlen, const char *path, const ole_ynode *n, const char *field, const char *what);

/* ---------------------------------------------------------------- description */
#define OLE_MAX_DROPPERS 64   /* per span */
#define OLE_MAX_PMASS 8       /* masses per pantograph */
#define OLE_MAX_PANTO 8

typedef struct {
    double tension_N;         /* N, > 0 */
    double mass_kg_m;         /* kg/m, > 0 */
    double EI_Nm2;            /* N m^2, >= 0 */
} ole_wire_def;

typedef struct {
    double length_m;                          /* > 0 */
    double mast_height_m;                     /* messenger support height at the span's first mast */
    double contact_lift_m;                    /* designed contact-wire height at the span's first mast above
                                                 mast_height_m - encumbrance_m (m, up +; 0: that height; the
                                                 model file's contact_height_m; ole_desc_contact_height_m) */
    int n_droppers;
    double dropper_x_m[OLE_MAX_DROPPERS];     /* from the span's first mast, strictly inside, increasing */
    double presag_m[OLE_MAX_DROPPERS];        /* designed contact-wire sag below the chord at each dropper (down +) */
    double presag_ratio;                      /* the sag's parabola 4 r L (x/L)(1 - x/L) (mid-span sag / length), which
                                                 gave presag_m; 0: presag_m is the table (between the droppers, and at
                                                 stitch droppers and hangers, the profile is linear in it, 0 at the masts) */
    double dropper_len_m[OLE_MAX_DROPPERS];   /* unstretched length override, NAN = computed (a fault) */
    int dropper_missing[OLE_MAX_DROPPERS];    /* 1 = absent (broken / missing) in the dynamic model */
    int n_hangers;                            /* compound catenary: hangers from the auxiliary messenger to the contact
                                                 wire, from the span's first mast, strictly inside, increasing */
    double hanger_x_m[OLE_MAX_DROPPERS];
    unsigned stitch_mask;                     /* bit i: extra wire i (a stitch wire, ole_xwire_def) hangs at this span's
                                                 first mast */
} ole_span_def;

/* a wire of the description: the contact wire and the messenger, then the extra wires */
typedef enum { OLE_WIRE_CONTACT = 0, OLE_WIRE_MESSENGER = 1, OLE_WIRE_EXTRA = 2 } ole_wire_id;
typedef enum { OLE_ROLE_CONTACT = 0, OLE_ROLE_MESSENGER, OLE_ROLE_STITCH, OLE_ROLE_AUXILIARY } ole_wire_role;

/* droppers of one kind: tension only, stiffness k or EA (then k = EA / unstretched length), self weight
 * (lumped half at each end) and the clamps at the lower and upper wire */
typedef struct {
    double stiffness_N_m;     /* > 0, or 0 with axial_stiffness_N */
    double axial_stiffness_N; /* EA (N), or 0 */
    double mass_kg_m;
    double clamp_lower_kg, clamp_upper_kg;
} ole_dropper_def;

/* a wire beyond the contact wire and the messenger (the model file's catenary.wires):
 *  - OLE_ROLE_CONTACT: a twin contact wire, beside the contact wire (2-D: at the same x), held by the
 *    same dropper clamps and steady arms (its vertical displacement shared there); its own penalty contact;
 *  - OLE_ROLE_STITCH: a stitch wire at each support it is given for, from before_m before the support to
 *    after_m after it, its ends clamped to the messenger (vertical displacement shared), with its stitch
 *    droppers to the contact wire;
 *  - OLE_ROLE_AUXILIARY: the auxiliary messenger of a compound catenary, anchored at both line ends, hung
 *    from the messenger by the span droppers (spans[].droppers_m) and carrying the contact wire by the
 *    hangers (spans[].hangers_m); designed height_m above the contact wire's designed profile. */
#define OLE_MAX_XWIRES 8
#define OLE_MAX_STITCH_DROPPERS 8
typedef struct {
    char name[32];                                    /* its name in the model file (catenary.wires[].name) */
    ole_wire_role role;
    ole_wire_def wire;
    double before_m, after_m;                         /* stitch: clamps on the messenger (m from the support) */
    int n_droppers;                                   /* stitch: its droppers, from the support (m; - before, + after) */
    double dropper_m[OLE_MAX_STITCH_DROPPERS];
    ole_dropper_def droppers;                         /* stitch: its droppers; auxiliary: the hangers */
    double height_m;                                  /* auxiliary: above the contact wire's designed profile */
} ole_xwire_def;

typedef struct {
    int wire;                 /* OLE_WIRE_CONTACT, OLE_WIRE_MESSENGER or OLE_WIRE_EXTRA + i (ole_desc.xwires[i];
                                 a stitch wire: the one at the support around x_m) */
    double x_m;               /* absolute position along the line */
    double mass_kg;           /* >= 0 */
    double stiffness_N_m;     /* >= 0: vertical spring to ground at the mass (a section insulator's or
                                 neutral section's mounting), about the static position; 0 = none */
} ole_mass_def;

/* A one-sided power spectral density of a height profile along the line (src/numeric/random.c):
 * S(Omega) in m^2/(rad/m) over Omega = 2 pi / lambda (rad/m), either the rational form
 * S = A Omega_c^2 / ((Omega^2 + Omega_r^2)(Omega^2 + Omega_c^2)) or a table of (lambda, S) points
 * interpolated log-log; realized over the band [lambda_min, lambda_max] with its own seed. */
typedef enum { OLE_PSD_NONE = 0, OLE_PSD_RATIONAL = 1, OLE_PSD_TABLE = 2 } ole_psd_kind;
typedef struct {
    ole_psd_kind kind;
    double A_m_rad, omega_r_rad_m, omega_c_rad_m;   /* rational: A (m rad), Omega_r, Omega_c (rad/m) */
    int n_table;
    double *table_omega_rad_m, *table_S;            /* table: n_table points, Omega increasing, S > 0 (allocated) */
    double wavelength_m[2];                         /* band: lambda_min < lambda_max (m) */
    int64_t seed;
} ole_psd_def;

/* random geometry of a catenary as built (catenary.random_geometry; src/model/random_geometry.c) */
typedef enum { OLE_RG_DESIGN = 0, OLE_RG_CONSTRUCTION = 1 } ole_rg_apply;
typedef struct {
    int on;                           /* 1: the model file gives catenary.random_geometry */
    int64_t seed;                     /* the errors' seed (the profile's is psd.seed, the same number) */
    ole_psd_def psd;                  /* the contact wire's height-error profile (kind NONE: none) */
    ole_rg_apply apply;               /* design: built into the static design; construction: droppers made for the
                                         ideal profile, then installed with the deviation */
    double dropper_length_sd_m, support_height_sd_m, dropper_position_sd_m;   /* Gaussian construction errors (m) */
} ole_rgeom_def;

/* vertical motion of a pantograph's base (the car-body roof), driving the chain's lowest spring and damper */
typedef enum { OLE_BASE_NONE = 0, OLE_BASE_TIME = 1, OLE_BASE_POSITION = 2, OLE_BASE_PSD = 3 } ole_base_kind;
typedef struct {
    ole_base_kind kind;
    int n;                            /* TIME / POSITION: table points */
    double *s, *z_m;                  /* n: time (s) or the pantograph's position along the line (m), increasing;
                                         the base's height from its static place (m, up +) (allocated) */
    ole_psd_def psd;                  /* PSD: over the pantograph's position, its own seed */
} ole_base_def;

typedef struct {
    int n_masses;                     /* >= 1; mass 0 is the head (in contact) */
    double mass_kg[OLE_MAX_PMASS];
    double k_N_m[OLE_MAX_PMASS];      /* [i]: spring from mass i to mass i+1, last to the base */
    double c_Ns_m[OLE_MAX_PMASS];     /* [i]: damper, same placement */
    double static_force_N;            /* constant upward force */
    int static_force_mass;            /* index of the mass it acts on */
    double aero_coeff_Ns2_m2;         /* aerodynamic uplift c v^2 */
    int aero_mass;
    double contact_stiffness_N_m;     /* penalty spring, compression only */
    double offset_m;                  /* distance behind the leading pantograph */
    ole_base_def base;                /* base excitation (kind NONE: the base stands still) */
} ole_panto_def;

/* Basquin S-N curve: N(S) = cycles (range / S)^slope at S >= knee; below the knee slope2
 * (0: a cut-off, no damage); knee 0: one slope; range 0: no curve given */
typedef struct { double range, cycles, slope, knee, slope2; } ole_sn_def;

typedef enum { OLE_FILTER_FFT = 0, OLE_FILTER_BUTTER = 1 } ole_filter_kind;
typedef enum { OLE_INT_IDA = 0, OLE_INT_NEWMARK = 1, OLE_INT_CVODE = 2 } ole_integrator_kind;
typedef enum { OLE_RED_NONE = 0, OLE_RED_MODAL = 1, OLE_RED_CMS = 2 } ole_reduction_kind;
/* the names of the integrators and reductions (the command line's --integrator / --reduction, the handle API's
 * integrator= / reduction=; run.c): the kind, or -1 for an unknown name; the names as a list for messages */
int ole_integrator_of_name(const char *name);
int ole_reduction_of_name(const char *name);
const char *ole_integrator_names(void);   /* "ida, newmark, cvode" */
const char *ole_reduction_names(void);    /* "none, modal, cms" */
const char *ole_integrator_name(int kind);   /* a kind's name; "ida" for any other number */
const char *ole_reduction_name(int kind);    /* a kind's name; "none" for any other number */

typedef struct {
    char name[128];
    char path[1024];                  /* the model file */
    /* catenary */
    int n_spans;
    ole_span_def *spans;
    double last_mast_height_m;        /* messenger support height at the last mast */
    double last_contact_lift_m;       /* the last mast's, as ole_span_def.contact_lift_m (0: last_mast_height_m - encumbrance_m) */
    double encumbrance_m;             /* messenger above contact wire at masts */
    ole_wire_def contact, messenger;
    char contact_name[32], messenger_name[32]; /* their names in catenary.wires ("": contact, messenger) */
    double dropper_stiffness_N_m;     /* tension only */
    double dropper_axial_stiffness_N; /* EA (N); > 0: each dropper's stiffness is EA / its unstretched length
                                         (then dropper_stiffness_N_m is 0 and the model sets each one) */
    double dropper_mass_kg_m;         /* self weight, lumped half at each end */
    double clamp_contact_kg, clamp_messenger_kg;
    int n_xwires;                     /* wires beyond the contact wire and the messenger */
    ole_xwire_def xwires[OLE_MAX_XWIRES];
    double steady_arm_mass_kg;        /* at each inner mast, on the contact wire */
    double steady_arm_stiffness_N_m;  /* vertical, 0 = none (the arm then only holds the wire statically) */
    double messenger_support_stiffness_N_m; /* 0 = vertically fixed */
    int n_masses;
    ole_mass_def *masses;             /* extra lumped masses */
    int n_irreg;                      /* contact-wire height irregularity table, 0 = none */
    double *irreg_x_m, *irreg_h_m;    /* n_irreg points: absolute x (increasing), height error (m, up +) */
    ole_rgeom_def random_geometry;    /* random geometry as built (on = 0: none) */
    double rayleigh_alpha_1_s, rayleigh_beta_s;
    double gravity_m_s2;
    /* pantographs */
    int n_panto;
    ole_panto_def panto[OLE_MAX_PANTO];
    /* simulation */
    double speed_kmh;
    double start_x_m, end_x_m;        /* leading pantograph's travel; end NAN = line end */
    double sample_hz;
    double window_m[2];
    ole_filter_kind filter;
    double cutoff_hz;
    double element_max_m;
    double rtol, atol_m;              /* IDA tolerances; atol for displacements */
    ole_integrator_kind integrator;
    double newmark_dt_s;              /* Newmark: fixed step (s) */
    double hht_alpha;                 /* Newmark: HHT alpha in [-1/3, 0] (0: average acceleration) */
    /* fatigue (optional section `fatigue:`; 0 where not given) */
    double cw_area_m2, cw_fibre_m, cw_E_Pa;   /* contact wire's section for its stress: area, distance to the
                                                 extreme (bottom) fibre, Young's modulus */
    double msg_area_m2, msg_fibre_m, msg_E_Pa; /* the messenger's, for its stress at the supports */
    double sw_area_m2, sw_fibre_m, sw_E_Pa;    /* the stitch wires', for their stress at their clamps, droppers, supports */
    ole_sn_def dropper_sn, cw_sn;     /* S-N curves of the droppers (N) and the contact wire (MPa) */
    /* wear index (optional section `wear:`) */
    double wear_bin_m;                /* position bin (m), default 0.5 */
    double wear_k, wear_hardness_Pa;  /* Archard k (-) and hardness H (Pa): k F s / H; default 1 and 1 (relative index, N m) */
    double arc_coeff_m3_As, arc_current_A; /* electrical wear per arcing second: coefficient (m^3 per A s) and current; default 0 */
} ole_desc;

/* Fill d from a parsed tree; every key is checked (unknown, missing, type, range).
 * The message names the file, the line and the dotted field. */
int ole_desc_from_yaml(const ole_ynode *root, const char *path, ole_desc *d, char *err, size_t errlen);
/* the keys a file accepts, one group per mapping: keys[0..n-1] are accepted in the
 * mapping at dotted path `parent` ("" the top level, "[]" marks the items of a
 * sequence, e.g. "catenary.spans[]"); static storage, never freed */
typedef struct { const char *parent; const char *const *keys; int n; } ole_key_group;
const ole_key_group *ole_model_file_keys(int *n_groups);
/* load + overrides (array of "KEY=VALUE") + validate */
int ole_desc_load(const char *path, const char *const *sets, int n_sets, ole_desc *d, char *err, size_t errlen);
void ole_desc_free(ole_desc *d);
/* the tables a PSD or a base definition owns: freed (the struct zeroed where they were), copied deep */
void ole_psd_def_free(ole_psd_def *p);
void ole_base_def_free(ole_base_def *b);
int ole_psd_def_copy(ole_psd_def *dst, const ole_psd_def *src);
int ole_base_def_copy(ole_base_def *dst, const ole_base_def *src);
double ole_desc_line_length(const ole_desc *d);
/* designed contact-wire height (m) at mast s (0 .. n_spans; the irregularity not included):
 * its mast_height_m - encumbrance_m + contact_lift_m */
double ole_desc_contact_height_m(const ole_desc *d, int s);
/* contact-wire height error at x (m, up +): the irregularity table linearly
 * interpolated, 0 outside it (and when there is none) */
double ole_desc_irregularity_m(const ole_desc *d, double x_m);
/* limits (src/input/limits.c): sizes known before anything is built.  Mesh nodes of both
 * wires; rough peak memory (bytes) of compiling the model and, with speed_kmh > 0,
 * of a run at that speed; the machine's physical memory; OLE_EINPUT with a message
 * when the estimate exceeds it */
double ole_desc_mesh_nodes(const ole_desc *d);
double ole_memory_estimate(const ole_desc *d, double speed_kmh);
double ole_machine_memory_bytes(void);
int ole_check_memory(const ole_desc *d, double speed_kmh, char *err, size_t errlen);

/* ---------------------------------------------------------------- sparse */
/* compressed-column matrix, square, 64-bit indices (SUNDIALS / klu_l) */
typedef struct {
    int64_t n, nnz;
    int64_t *colptr;   /* n+1 */
    int64_t *rowind;   /* nnz, sorted within a column */
    double *val;       /* nnz */
} ole_csc;

void ole_csc_free(ole_csc *A);
/* y = A x */
void ole_csc_mul(const ole_csc *A, const double *x, double *y);

/* ---------------------------------------------------------------- model */
typedef struct {
    int wire;          /* index into ole_model.wires */
    double x_m;
    int dof_u, dof_r;  /* global DOF of displacement / rotation, -1 if constrained */
    int tie;           /* the node whose vertical displacement this one shares (a clamp: a stitch wire's end on the
                          messenger, a twin contact wire at a dropper clamp or steady arm); itself otherwise */
} ole_node;

/* a wire of the compiled model: the description's wires, a stitch wire once per support it hangs at.
 * Order: the contact wires first (the contact wire, then a twin), then the messenger, then the rest. */
typedef enum { OLE_END_ANCHORED = 0, OLE_END_SUPPORT, OLE_END_CLAMPED } ole_end_kind;
typedef struct {
    char name[32];
    int role;               /* ole_wire_role */
    int def;                /* its description: OLE_WIRE_CONTACT, OLE_WIRE_MESSENGER, OLE_WIRE_EXTRA + i */
    ole_wire_def w;
    double x0_m, x1_m;      /* extent */
    int end[2];             /* ole_end_kind at x0_m and x1_m: anchored (vertically fixed), on the mast's support
                               (the messenger), clamped to another wire (vertical displacement shared) */
    int end_wire[2];        /* clamped: that wire; -1 */
    int mast;               /* a stitch wire: the support it hangs at; -1 */
    int first, end_node;    /* its nodes: [first, end_node) */
    double height_m;        /* auxiliary: designed height above the contact wire's profile */
} ole_model_wire;

enum { OLE_DROPPER_SPAN = 0, OLE_DROPPER_STITCH, OLE_DROPPER_HANGER };
typedef struct {
    int span;               /* span index (a stitch dropper: the span it lies in) */
    int k;                  /* index within span (a stitch dropper: within its stitch wire) */
    double x_m;             /* absolute */
    double xs_m;            /* from its span's first mast */
    int node_c, node_m;     /* lower / upper node (the contact wire's / the messenger's in a simple catenary) */
    double stiffness_N_m;
    double static_force_N;  /* tension in the static equilibrium */
    double length_m;        /* unstretched length (computed or override) */
    double static_len_m;    /* stretched length in equilibrium = height difference */
    int missing;
    int kind;               /* OLE_DROPPER_SPAN, _STITCH (to a stitch wire), _HANGER (compound: auxiliary to contact) */
    int wire_lo, wire_up;   /* the wires it joins (ole_model.wires) */
    int mast;               /* a stitch dropper: its stitch wire's support; -1 */
    double presag_m;        /* the designed sag of the contact wire's profile below the chord there */
    ole_dropper_def def;    /* stiffness or EA, self weight, clamp masses */
} ole_dropper;

/* the random geometry of a compiled model as realized from its description's random_geometry
 * (src/model/random_geometry.c) */
typedef struct ole_rgeom {
    double dx_m;                  /* the height-error profile's grid: x = k dx_m from the first mast, k < n */
    int64_t n;
    double *h_m;                  /* n: the contact wire's height error (m, up +); NULL without a PSD */
    double *surf_m;               /* n: the part of it the wire's held points (droppers, masts) do not carry: a
                                     stress-free offset of its running surface in the contact law; NULL: none */
    double sigma_m, psd_sigma_m;  /* the profile's RMS over the line; the PSD's sigma over its band */
    int n_freq;                   /* frequencies of the spectral representation in the band */
    double *dropper_dlen_m;       /* n_droppers: dropper length errors (made long +) */
    double *dropper_dx_m;         /* n_droppers: dropper position errors along the line (as applied, m) */
    double *mast_dh_m;            /* n_masts: support height errors (up +) */
    double dlen_rms_m, dx_rms_m, dh_rms_m;   /* their RMS over the line */
} ole_rgeom;

typedef struct ole_model {
    ole_desc desc;                /* copy (owns its arrays) */
    int n_wires;
    ole_model_wire *wires;        /* ole_model_wire: the contact wires first */
    int n_cw;                     /* contact wires (1, or 2: twin contact wires): wires 0 .. n_cw - 1 */
    int wire_msg;                 /* the messenger's index in wires */
    int n_nodes;
    ole_node *nodes;              /* wire by wire in the order of wires, each by increasing x: the contact wires'
                                     nodes first, then the messenger's, then the other wires' */
    int n_nodes_c;                /* nodes on the contact wires */
    int n_dof;                    /* free catenary DOFs ("unknowns") */
    int n_masts;
    double *mast_x_m;             /* n_masts */
    int *mast_node_c;             /* contact-wire node at each mast */
    int *mass_node;               /* desc.n_masses: the node of each extra lumped mass */
    int n_droppers;
    ole_dropper *droppers;
    /* sparse matrices on the free DOFs, droppers taut; same pattern */
    ole_csc M, K, C;
    /* static equilibrium */
    double *y_static;             /* 2*n_nodes: absolute height (m) and slope of every node */
    double *steady_arm_force_N;   /* n_masts: static upward force the steady arm exerts (0 at end masts) */
    double *support_reaction_N;   /* n_masts: messenger support reactions */
    double contact_end_reaction_N[2];
    double *end_reaction_N;       /* 2 n_wires: the vertical reaction at each end of each wire where anchored (0 elsewhere) */
    double total_weight_N;        /* wires, clamps, arms, masses */
    int *keep;                    /* 2*n_nodes: full DOF -> free DOF, -1 constrained */
    double wave_speed_m_s;
    int warn_compression;         /* droppers needing compression in statics */
    int compression_dropper;      /* the one needing the most (index into droppers), -1 none */
    double compression_N;         /* the compression it needs (N, > 0) */
    ole_rgeom *rg;                /* realized random geometry; NULL: none (catenary.random_geometry absent) */
} ole_model;

int ole_model_compile(const ole_desc *d, ole_model **out, char *err, size_t errlen);
/* d checked against the machine's memory, then compiled; a dropper that would need compression to
 * hold the designed profile is a failure (OLE_ENUM, naming it): what every run builds (model_build.c) */
int ole_model_build(const ole_desc *d, ole_model **out, char *err, size_t errlen);
void ole_model_free(ole_model *m);
/* contact-wire element containing x: returns the node pair index (into nodes) and
 * Hermite shape values N[4] for (u_i, r_i, u_j, r_j) and the element length */
int ole_contact_element(const ole_model *m, double x_m, int *ni, int *nj, double N[4]);
/* the same on any wire (an index into ole_model.wires) */
int ole_wire_element(const ole_model *m, int wire, double x_m, int *ni, int *nj, double N[4]);
/* the description's wire (OLE_WIRE_CONTACT, OLE_WIRE_MESSENGER, OLE_WIRE_EXTRA + i) of a model wire's name, or
 * of "contact" / "messenger"; -1 none */
int ole_model_wire_def(const ole_model *m, const char *name);
/* displacement (from static) of a wire (an index into ole_model.wires) at x, from a DOF vector */
double ole_wire_disp(const ole_model *m, int wire, double x_m, const double *u);

/* ---------------------------------------------------------------- eigen */
/* lowest nev eigenpairs of K x = lambda M x (K, M symmetric, full storage, M SPD);
 * lambda ascending; modes (n x nev column-major, M-normalised) may be NULL.
 * sigma: shift (rad/s)^2 for shift-invert */
int ole_eig_arpack(const ole_csc *K, const ole_csc *M, int nev, double sigma,
                   double *lambda, double *modes, char *err, size_t errlen);
int ole_eig_dense(const ole_csc *K, const ole_csc *M, int nev,
                  double *lambda, double *modes, char *err, size_t errlen);

/* spectrum slicing (src/numeric/eigen_slice.c): the lowest nev pairs (nev > 0) or every pair below
 * lambda_max (nev <= 0) of K x = lambda M x, K and M banded (DOFs along the line, band <= 64),
 * lambda >= 0; shift-invert Lanczos per slice on the band LDL^T of K - sigma M, every slice
 * checked by Sylvester's inertia.  Allocates *lambda (ascending), *modes (n x *n_out,
 * M-normalised; modes may be NULL), *resid (|K x - lambda M x| / |K x|; may be NULL). */
typedef struct {
    int slice_modes;                               /* pairs asked of one slice (0: default) */
    void (*progress)(double fraction, void *ctx);  /* called after each slice (may be NULL) */
    void *progress_ctx;
} ole_slice_opts;
typedef struct {
    int n_slices, n_retries;
    int n_arpack;              /* slices where the own Lanczos did not converge and ARPACK solved */
    int n_bounds;              /* the slice boundaries (the first: the lower end of the search) */
    double *bound;             /* (rad/s)^2 */
    int64_t *count_below;      /* their inertia counts: eigenvalues below bound[i] */
    double resid_max;          /* max over the pairs of |K x - lambda M x| / |K x| */
} ole_slice_info;
int ole_eig_slice(const ole_csc *K, const ole_csc *M, int nev, double lambda_max, const ole_slice_opts *o,
                  int *n_out, double **lambda, double **modes, double **resid, ole_slice_info *info,
                  char *err, size_t errlen);
void ole_slice_info_free(ole_slice_info *info);

enum { OLE_MODES_CACHE_OFF = 0, OLE_MODES_CACHE_MISS, OLE_MODES_CACHE_HIT, OLE_MODES_CACHE_STALE,
       OLE_MODES_CACHE_FOREIGN };   /* FOREIGN: the entry was written on a machine of the other byte order: not read,
                                       the basis computed here, the entry left as it is */
/* the cache's size limit (bytes; 0: none): after a run writes an entry, the least recently used entries are
 * removed while the cache's folder holds more (modes_cache_limit.c) */
#define OLE_MODES_CACHE_MAX_DEFAULT 4294967296.0   /* 4 GiB: about 55 bases of 1800 modes of the reference model */
/* SIZE: bytes, or a number with K, M, G or T (x 1024^k), e.g. "4G", "500M"; 0: no limit */
int ole_modes_cache_parse_size(const char *s, double *bytes, char *err, size_t errlen);
/* $OLESIM_MODES_CACHE_MAX when set (a bad value: OLE_EINPUT with a message naming it), else the default */
int ole_modes_cache_max_env(double *bytes, char *err, size_t errlen);

/* modal basis of the catenary (droppers taut, pantographs excluded; src/reduce/modal.c):
 * the lowest modes of K x = w^2 M x, M-normalised (phi^T M phi = I) */
typedef struct ole_modes {
    int n_dof, n_modes;
    double *omega2;            /* n_modes: w^2 ascending, (rad/s)^2 */
    double *phi;               /* n_dof x n_modes, column-major */
    double t_eigen_s;          /* wall time of the eigen-solve */
    int dense;                 /* 1: LAPACK (all or many modes of a small model), 0: sliced (or ARPACK) */
    int n_slices;              /* sliced solve: slices (0: not sliced) */
    double resid_max;          /* sliced solve: max |K phi - w^2 M phi| / |K phi| */
} ole_modes;
/* n_modes > 0: that many; else every mode up to fmax_hz (> 0) */
int ole_modes_compute(const ole_model *m, int n_modes, double fmax_hz, ole_modes *b, char *err, size_t errlen);
/* the same with the slicing options (progress callback; so may be NULL) */
int ole_modes_compute_opts(const ole_model *m, int n_modes, double fmax_hz, const ole_slice_opts *so,
                           ole_modes *b, char *err, size_t errlen);
void ole_modes_free(ole_modes *b);
/* number of the basis' modes at or below fmax_hz */
int ole_modes_count_below(const ole_modes *b, double fmax_hz);

/* ---------------------------------------------------------------- filter, stats */
/* zero-phase FFT low pass: components above fc_hz set to zero (out may be x) */
int ole_lowpass_fft(const double *x, size_t n, double fs_hz, double fc_hz, double *out);
/* zero-phase Butterworth (forward-backward), order per pass */
int ole_lowpass_butter(const double *x, size_t n, double fs_hz, double fc_hz, int order, double *out);

typedef struct {
    double mean_N, std_N, stat_max_N, stat_min_N, max_N, min_N, loss_pct;
    size_t n;      /* samples in the window */
} ole_force_stats;
/* statistics of EN 50318 over samples with x in [x0, x1]; raw force for loss of contact */
int ole_force_stats_compute(const double *x_m, const double *f_raw, const double *f_filt,
                            size_t n, double x0, double x1, ole_force_stats *s);
/* mean, extremes and range (max - min) of a signal over samples with x in [x0, x1]
 * (EN 50318's third criterion: the range of the contact point's height) */
typedef struct { double mean, min, max, range; size_t n; } ole_range_stats;
int ole_range_stats_compute(const double *x_m, const double *v, size_t n, double x0, double x1, ole_range_stats *s);
/* the model's low-pass (d->filter, d->cutoff_hz) on a signal sampled at fs_hz */
int ole_lowpass_desc(const ole_desc *d, const double *x, size_t n, double fs_hz, double *out);

/* ---------------------------------------------------------------- dynamic run */
#define OLE_MAX_SNAP 16
typedef struct {
    double speed_kmh;           /* > 0 */
    ole_integrator_kind integrator;
    double rtol, atol_m;        /* IDA: relative, absolute (displacements, m) */
    int moving_force;           /* 1: each pantograph is replaced by its constant force (tests) */
    double panto_z0_m;          /* initial upward displacement of every pantograph mass (tests; 0 = static) */
    int ida_full_jacobian;      /* IDA: 1 = factorize the whole 2(n+P) Jacobian (SUNDIALS' KLU module);
                                   0 = eliminate the velocities first (n+P unknowns, default) */
    double newmark_dt_s;        /* Newmark: fixed step (s), default 1e-3; <= 0 = the default */
    double hht_alpha;           /* Newmark: HHT alpha in [-1/3, 0]; 0 = average acceleration (default) */
    void (*newmark_step_fn)(double t, const double *y, void *ctx); /* tests: after every Newmark step, y = [u, v, z, zd] (modal: [q, qd, z, zd]) */
    void *newmark_step_ctx;
    /* modal reduction (src/reduce/modal*.c, integrate_modal.c) */
    int reduction;              /* OLE_RED_NONE (full FE model), OLE_RED_MODAL, or OLE_RED_CMS (component modes per span,
                                   src/reduce/cms*.c: every span's fixed-interface modes up to fmax_hz) */
    int n_modes;                /* modal: number of modes (> 0), or 0 with fmax_hz */
    double fmax_hz;             /* modal: every mode up to this frequency when n_modes == 0; cms: each span's modes up to it */
    const ole_modes *modes;     /* modal: precomputed basis (NULL: computed in ole_simulate); its first modes are used */
    const char *modes_cache_dir;/* modal, modes == NULL: the basis cache's directory (NULL: no cache; modes_cache.c) */
    double modes_cache_max_bytes;/* its size limit (0: none; ole_run_opts_default: OLE_MODES_CACHE_MAX_DEFAULT) */
    void (*eigen_progress)(double fraction, void *ctx);  /* modal: called during the eigen-solve (may be NULL) */
    void *eigen_progress_ctx;
    int modal_static;           /* modal: 1 (default) = static correction: the droppers' correction vectors in the basis and
                                   the contact point's residual flexibility in series with kc; 0 = the modes alone */
    double modal_contact_step_m;/* modal_static: also a contact-wire correction vector every this many metres (0 = none, default) */
    int forces_all;             /* line_forces.csv: every dropper and mast (1) or those in the window (0, default) */
    void (*progress)(double fraction, void *ctx);
    void *progress_ctx;
    int n_snapshots;            /* wire shapes at these positions of the leading contact point (src/system/snapshot.c) */
    double snapshot_x_m[OLE_MAX_SNAP];
    int summary_only;           /* ole_write_outputs: 1 = summary.json alone (a Monte Carlo sample); 0 = every file */
    int allow_short_window;     /* 0 (default): a window the run does not cover whole is refused (OLE_EINPUT) before
                                   the run; 1: the statistics use the part covered (it must still overlap the run) */
} ole_run_opts;

enum { OLE_EV_DROPPER_SLACK, OLE_EV_DROPPER_TAUT, OLE_EV_CONTACT_LOSS, OLE_EV_CONTACT_RESTORE, OLE_EV_KINDS };
typedef struct {
    double t_s, x_m;            /* time, position of the event (dropper / contact point) */
    int kind;                   /* OLE_EV_* */
    int index;                  /* dropper or pantograph index */
    int wire;                   /* a contact event: the contact wire (0; twin contact wires 0 or 1) */
} ole_event;

typedef struct {
    int n_panto, n_masts;
    size_t n_samples;
    double sample_hz;
    double *t_s;                /* n_samples */
    double *x_m;                /* n_panto x n_samples (pantograph p at [p * n_samples + k]) */
    double *force_N;            /* contact force, unfiltered (on twin contact wires: the sum of the two) */
    double *force_filt_N;       /* filtered (post-processing) */
    double *head_m;             /* head height (absolute) */
    double *wire_m;             /* contact-wire displacement from static at the contact point (twin contact wires: their mean) */
    int n_cw;                   /* contact wires (ole_model.n_cw) */
    double *wire_force_N;       /* n_cw > 1: (n_panto n_cw) x n_samples, each contact wire's share of the force
                                   (pantograph p, wire w at [(p * n_cw + w) * n_samples + k]); NULL with one */
    double *uplift_m;           /* n_masts x n_samples: contact-wire displacement at every mast */
    ole_event *events;          /* logged events (capacity fixed before the run) */
    size_t n_events, cap_events;
    long ev_count[OLE_EV_KINDS];
    /* statistics (post-processing) */
    ole_force_stats stats[OLE_MAX_PANTO];
    double *support_uplift_max_m; /* n_masts: largest upward displacement over the run */
    double uplift_max_m;        /* over the masts inside the window */
    double *head_filt_m;        /* n_panto x n_samples: head height filtered as the force (post-processing) */
    ole_range_stats head[OLE_MAX_PANTO];  /* filtered head height over the window: range = contact_range */
    double wire_uplift_max_m[OLE_MAX_PANTO]; /* largest contact-wire uplift at the contact point in the window */
    int n_snap;                 /* snapshots (src/system/snapshot.c): asked position, position and time taken (NAN: not reached) */
    double snap_x_m[OLE_MAX_SNAP], snap_at_m[OLE_MAX_SNAP], snap_t_s[OLE_MAX_SNAP];
    double *snap_u;             /* n_snap x n_nodes: every node's displacement from the static equilibrium */
    /* solver counters and timing */
    long steps, res_evals, jac_evals, factorizations;
    double simulated_s;
    double t_setup_s, t_static_s, t_eigen_s, t_integration_s, t_post_s;
    int n_modes;                /* modal run: modes used (0: full model) */
    double modes_fmax_hz;       /* modal run: frequency of the highest mode used */
    int n_static;               /* modal run: static correction vectors added to the modes */
    /* forces in the line at every output sample (line_forces.c; sized before the time loop) */
    int n_live;                 /* droppers of the dynamic model (not missing) */
    int *live_dropper;          /* n_live: index into ole_model.droppers */
    double *dropper_N;          /* n_live x n_samples: dropper tension (>= 0, 0 while slack) */
    double *support_N;          /* n_masts x n_samples: messenger support's vertical reaction (up +) */
    double *arm_N;              /* n_masts x n_samples: steady arm's vertical force on the contact wire (up +; 0 at end masts) */
    int n_sloc, *sloc_node;     /* contact-wire stress locations (stress.c: dropper clamps, then steady arms): nodes */
    int *sloc_what;             /* n_sloc: the dropper whose clamp it is (index into ole_model.droppers), or -1 - mast */
    int n_xloc, *xloc_node;     /* stitch-wire stress locations (stress.c: clamps, dropper clamps, supports): nodes */
    int *xloc_what;             /* n_xloc: OLE_SLOC_CLAMP, _DROPPER, _SUPPORT (0, 1, 2) */
    double *xw_kappa;           /* n_xloc x n_samples: the stitch wires' curvature there (1/m, static + dynamic) */
    double *cw_kappa;           /* n_sloc x n_samples: contact-wire curvature w'' there (1/m, static + dynamic) */
    int *msg_node;              /* n_masts: the messenger's node at each support (-1: none) */
    double *msg_kappa;          /* n_masts x n_samples: the messenger's curvature there (1/m, static + dynamic) */
    double *kappa0;             /* n_sloc + n_masts + n_xloc: the static curvature at the stress locations, then at the
                                   messenger's supports, then at the stitch wires' locations (1/m; line_forces.c, once
                                   before the time loop) */
    int *sup_dof;               /* n_masts x OLE_SUP_ROW: free DOFs of each support's dynamic reaction (ole_support_functionals: a fixed support's row of K, or -k_s at a spring's DOF; -1: unused) */
    double *sup_k;              /* n_masts x OLE_SUP_ROW: their coefficients (N/m) */
    int modes_cache;            /* modal run: OLE_MODES_CACHE_OFF / _MISS / _HIT / _STALE (an invalid entry recomputed) / _FOREIGN */
    int cms_components;         /* component-mode run: distinct span components (each one eigen-solve) */
    int cms_interface;          /* component-mode run: interface unknowns (the masts' DOFs, kept physical) */
    int cms_cache_hits;         /* component-mode run: components read from the basis cache */
} ole_results;
#define OLE_SUP_ROW 8

void ole_run_opts_default(const ole_desc *d, ole_run_opts *o);
/* time integration from the static equilibrium; fills the samples and events */
int ole_simulate(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* filter and EN 50318 statistics over the model's window */
int ole_postprocess(const ole_model *m, ole_results *r, char *err, size_t errlen);
/* a run as every front end makes it: the memory the run needs checked (OLE_EINPUT), ole_simulate,
 * ole_postprocess; r->t_integration_s (less a modal run's t_eigen_s) and r->t_post_s set */
int ole_run_model(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
void ole_results_free(ole_results *r);
/* output folder: summary.json, contact.csv, supports.csv, geometry.csv, events.csv (atomic writes) */
int ole_write_outputs(const ole_model *m, const ole_run_opts *o, const ole_results *r,
                      const char *dir, char *err, size_t errlen);
int ole_write_summary_json(const ole_model *m, const ole_run_opts *o, const ole_results *r,
                           FILE *f);
/* the whole folder of a run (olesim run's, without the plots): snapshots.csv when taken, then ole_write_outputs */
int ole_write_run(const ole_model *m, const ole_run_opts *o, const ole_results *r, const char *dir, char *err, size_t errlen);
/* mkdir -p DIR: 0 on success (or if it exists), -1 with errno set */
int ole_mkdir_p(const char *dir);
/* before a run into dir: removes every file an earlier run wrote there (its ledger, olesim-outputs.txt, and a
 * summary.json of an olesim without one), nothing else (docs/commands.md, "Output folder of run") */
int ole_output_prepare(const char *dir, char *err, size_t errlen);

/* ---------------------------------------------------------------- elasticity */
/* e(x) = uplift / force (m/N) at x0, x0 + step, ... <= x1 (at most n_max points) */
int ole_elasticity(const ole_model *m, double x0, double x1, double step, double force_N,
                   double *x_out, double *e_out, int n_max, int *n_out, char *err, size_t errlen);
/* the same on a wire of the description (OLE_WIRE_CONTACT: the contact wires, twin ones sharing the force
 * equally, their mean uplift; OLE_WIRE_MESSENGER; OLE_WIRE_EXTRA + i: that wire, at the points where it
 * runs: a stitch wire's only within its extents) */
int ole_elasticity_on(const ole_model *m, int def, double x0, double x1, double step, double force_N,
                      double *x_out, double *e_out, int n_max, int *n_out, char *err, size_t errlen);
/* (max - min) / (max + min) */
double ole_uniformity(const double *e, int n);

/* ---------------------------------------------------------------- validation */
#define OLE_NQ 8
extern const char *const ole_quantity_names[OLE_NQ];   /* mean_N, std_N, ... loss_pct */
typedef struct {
    char name[128];
    char model[1024];           /* model path (resolved relative to the case file) */
    double speed_kmh;
    int n_sets;
    char **sets;                /* extra --set overrides of the case */
    double band[OLE_NQ][2];     /* NAN where the case gives no band */
    struct ole_measured *measured; /* EN 50318 second stage (src/validate/measured.h): a measured record; NULL: bands */
} ole_case;
int ole_case_load(const char *path, ole_case *c, char *err, size_t errlen);
void ole_case_free(ole_case *c);
/* the keys a validation case file accepts (ole_key_group: see ole_model_file_keys) */
const ole_key_group *ole_case_file_keys(int *n_groups);
/* the 8 row values of pantograph 0 in the order of ole_quantity_names */
void ole_case_values(const ole_results *r, double v[OLE_NQ]);
/* a row's verdict: 1 when the band is NAN (none) or v lies in it (1e-9 of slack) */
int ole_case_row_pass(const double band[2], double v);

/* ---------------------------------------------------------------- data folder */
/* The folder of the shipped data (scripts/plot-run.sh, scripts/plots/, models/,
 * validation/): $OLESIM_DATADIR, else the checkout of the running program, else
 * <program dir>/../share/olesim, else the build-time datadir (src/base/datadir.c).
 * Writes the folder into buf; 0 when it holds scripts/plot-run.sh, -1 otherwise
 * (buf then names the last place looked at). */
int ole_datadir(char *buf, size_t n);

/* ---------------------------------------------------------------- routes */
/* A route (src/input/route_file.c, src/integrate/route.c): an ordered chain of tension sections joined by
 * overlaps, where the last spans of one section and the first spans of the next hang from the
 * same masts.  Each section is its own catenary, compiled on its own (FE model and statics):
 * sections are mechanically independent (each wire anchored at both ends, masts rigid), so they
 * interact only through the pantographs.  Pantographs and simulation are the route's.  A model
 * file without `route:` is a one-section route. */
#define OLE_MAX_SECTIONS 512
typedef struct {
    char name[64];
    ole_desc d;               /* the section as a model: its catenary; pantographs, simulation, fatigue and wear
                                 copied from the route file (the integrator sets the section's own start and window);
                                 positions inside its catenary (masses, irregularities) are local: from its first mast */
    double x0_m;              /* route chainage of its first mast */
    double length_m;          /* its first to its last mast */
    int overlap_spans;        /* spans shared with the previous section (0 for the first) */
    double own_m[2];          /* chainage it answers for in per-section statistics: from the middle of the overlap with
                                 the previous section (its first mast for the first) to the middle of the next
                                 overlap (its last mast for the last); consecutive sections' own_m meet */
} ole_route_section;

typedef struct {
    char name[128], path[1024];
    int n_sec;
    ole_route_section *sec;   /* n_sec, in chainage order */
    ole_desc d;               /* route-level description: pantographs, simulation (start_x_m, end_x_m, window_m in route
                                 chainage), fatigue, wear, filter; its catenary is section 0's (a one-section route: the model) */
    double length_m;          /* chainage of the route's last mast */
    int n_masts;              /* every mast of the route, in chainage order, an overlap's masts once */
    double *mast_x_m;         /* n_masts: chainage */
} ole_route;
/* load a model file as a route: with `route:` its sections; without, the file as one section.
 * Overrides as ole_desc_load (dotted paths; route.sections.K.catenary... inside a route). */
int ole_route_load(const char *path, const char *const *sets, int n_sets, ole_route *r, char *err, size_t errlen);
void ole_route_free(ole_route *r);

typedef struct {
    double t_s, x_m;          /* time, chainage */
    int kind;                 /* OLE_EV_*: dropper slack/taut (index: the dropper in its section's list), contact loss /
                                 restore of one wire (index: the pantograph) */
    int index, section;
} ole_route_event;

typedef struct {
    double t_on_s, t_off_s;   /* integrated from / until (NAN: never) */
    double compile_s;         /* wall time compiling it (FE model, statics, system) */
    double bytes;             /* memory of its compiled model, system and integrator state while active */
    int n_masts;
    double *mast_x_m;         /* n_masts: chainage */
    double *uplift_max_m;     /* n_masts: largest contact-wire uplift at each of its masts while integrated */
    long ev_count[OLE_EV_KINDS];
    double contact_s[OLE_MAX_PANTO];        /* time pantograph p was in contact with this section's wire (s) */
    ole_force_stats stats[OLE_MAX_PANTO];   /* post-processing: the total force over own_m */
} ole_route_sec_result;

typedef struct {
    int n_panto, n_sec;
    size_t n_samples;
    double sample_hz;
    double *t_s;              /* ns */
    double *x_m;              /* np x ns: chainage of pantograph p's contact point ([p * ns + k]) */
    double *force_N;          /* np x ns: total contact force, the sum over the wires it touches */
    double *force_filt_N;     /* np x ns: filtered (post-processing) */
    double *head_m;           /* np x ns: head height (absolute, m) */
    int *wire_sec;            /* np x ns x 2 ([(p * ns + k) * 2 + j]): the sections whose contact wire lies over the
                                 head (j = 0 the lower index; -1 none) */
    double *wire_force_N;     /* np x ns x 2: the force on each of them (N, >= 0) */
    ole_route_sec_result *sec;/* n_sec */
    ole_route_event *events;
    size_t n_events, cap_events;
    long ev_count[OLE_EV_KINDS];
    ole_force_stats stats[OLE_MAX_PANTO];   /* post-processing: over simulation.window_m (chainage) */
    long steps, factorizations;
    double simulated_s, t_compile_s, t_integration_s, t_post_s;
    int max_active;           /* most sections integrated at once */
    double peak_bytes;        /* most memory of the sections integrated at once (sum of their `bytes`) */
} ole_route_results;

/* called once per section, after its last step, with its compiled model and its own record over the
 * samples it was integrated (an ole_results of that model: force_N = its wire's share, x_m local, t_s
 * route time, its droppers' and supports' forces, events); both are freed when it returns.  A nonzero
 * return stops the run with that code (err filled). */
typedef int (*ole_section_done_fn)(void *ctx, int sec, const ole_model *m, const ole_results *r,
                                   char *err, size_t errlen);
typedef struct {
    ole_run_opts o;           /* speed, Newmark step, progress ... (ole_run_opts_default of the route's desc) */
    int all_active;           /* 1: integrate every section over the whole run (tests of the activation) */
    ole_section_done_fn section_done;
    void *section_done_ctx;
    int no_plots;             /* 1: ole_route_write_outputs draws no plots (0, the default: scripts/plot-route.sh) */
} ole_route_opts;
void ole_route_opts_default(const ole_route *rt, ole_route_opts *o);
/* Newmark over the sections that matter: a section joins when a pantograph comes within reach of
 * its contact wire and leaves when every pantograph has passed its last mast */
int ole_route_simulate(const ole_route *rt, const ole_route_opts *o, ole_route_results *res, char *err, size_t errlen);
int ole_route_postprocess(const ole_route *rt, ole_route_results *res, char *err, size_t errlen);
void ole_route_results_free(ole_route_results *r);
/* output folder of a route run (docs/commands.md) */
int ole_route_write_outputs(const ole_route *rt, const ole_route_opts *o, const ole_route_results *r,
                            const char *dir, char *err, size_t errlen);
/* the per-section outputs (src/output/route_output.c): an ole_section_done_fn writing DIR/sections/NN-NAME/
 * (droppers.csv, damage.csv, support_forces.csv, wear.csv, cw_stress.csv with fatigue.contact_wire) from
 * the section's model and record, keeping only the few numbers below for summary.json.  Set rt and dir,
 * the rest zero, and pass it as section_done_ctx with section_done = ole_route_section_writer:
 * ole_route_write_outputs then finds it in the options. */
typedef struct {
    int done;                 /* 1 once its files are written */
    int unknowns;             /* its model's free DOFs */
    double dropper_force_max_N, dropper_force_range_max_N;   /* over its droppers and its record (N) */
    double cw_stress_range_max_MPa;                          /* NAN without fatigue.contact_wire */
    double damage_max;                                       /* largest Miner damage of a dropper or contact-wire
                                                                location (NAN without an S-N curve) */
    double wear_index_max, wear_index_max_x_m;               /* its wear bins: the largest, its centre (chainage) */
} ole_route_sec_summary;
typedef struct {
    const ole_route *rt;
    char dir[4096];
    ole_route_sec_summary sec[OLE_MAX_SECTIONS];
} ole_route_writer;
int ole_route_section_writer(void *ctx, int sec, const ole_model *m, const ole_results *r, char *err, size_t errlen);
/* DATADIR/scripts/plot-route.sh DIR (ole_datadir); OLE_EIO with the script's message when a plot is not written */
int ole_route_plot(const char *dir, char *err, size_t errlen);

/* ---------------------------------------------------------------- stepping from outside (src/integrate/step.c)
 * The catenary stepped by a caller at a fixed step, for hardware-in-the-loop rigs and co-simulation with an
 * outside pantograph or multibody model (docs/stepping.md).  The physics of a full Newmark run (ole_simulate
 * with OLE_INT_NEWMARK): the same system (penalty contact, tension-only droppers, Rayleigh damping), the same
 * Newmark / HHT step; each pantograph of the model is moved from outside or by its own mass chain.  Each
 * step: every head's end-of-step state in (ole_head_in), every contact's force and the wire's height out
 * (ole_head_out).  Nothing is allocated and no file is touched in a step; a step's work is bounded (at most 8
 * active-set passes, a band refactorization from the first changed row when a dropper slackens or tautens). */
enum {
    OLE_HEAD_CHAIN = 0,     /* the model's own pantograph (its mass chain), as a run */
    OLE_HEAD_MOTION,        /* the head's end-of-step displacement given (a rig's measured head; an outside model stepped
                               with the force it predicts, force_next_N) */
    OLE_HEAD_COMPLIANT,     /* z(t1) = z_m - compliance_m_N F(t1): an outside model's response to the end-of-step contact
                               force, solved with the catenary's step (no coupling lag) */
    OLE_HEAD_FORCE          /* the contact force given (a rig's measured force); out: the wire's height to follow */
};
typedef struct {
    int mode;               /* OLE_HEAD_* */
    double z_m;             /* the head's displacement from its static position at the step's end (m, up +);
                               COMPLIANT: the displacement it would have were the end-of-step contact force 0 */
    double zd_m_s;          /* its velocity (m/s; MOTION, COMPLIANT: the one force_next_N extrapolates with) */
    double compliance_m_N;  /* COMPLIANT: dz(t1) / dF(t1) of the head, taken > 0 for a head the force pushes down */
    double force_N;         /* FORCE: the contact force on the wire (N, upward; 0: no contact) */
} ole_head_in;
typedef struct {
    double x_m;             /* the contact point at the step's end */
    double force_N;         /* the contact force at the step's end (N) */
    double force_next_N;    /* the contact force extrapolated to the next step's end, F + h dF/dt (dF/dt from the head's
                               velocity and the wire's under the moving point; >= 0): what an explicit coupling applies */
    double wire_m;          /* the contact wire's height at the contact point (m, absolute) */
    double wire_rate_m_s;   /* its rate along the moving contact point: N(x) v + V d(height)/dx (m/s) */
    double head_m;          /* the head's height used (m, absolute; FORCE: the wire's plus the penalty spring's) */
    int contact;            /* 1: in contact (force > 0) */
} ole_head_out;
typedef struct {
    double dt_s;            /* the fixed step (s); <= 0: simulation.newmark_dt_s (1 ms) */
    double speed_kmh;       /* <= 0: simulation.speed_kmh */
} ole_step_opts;
typedef struct {
    int n_panto;
    double dt_s, speed_m_s;
    double duration_s;      /* the duration of ole_simulate's run of this model at this speed */
    double x0_m[OLE_MAX_PANTO];            /* each contact point at t = 0 (simulation.start_x_m - offset_m) */
    double static_force_N[OLE_MAX_PANTO];  /* the static contact force (the static force and the aerodynamic uplift) */
    double head_static_m[OLE_MAX_PANTO];   /* the head's height at z = 0 */
    double contact_stiffness_N_m[OLE_MAX_PANTO];
} ole_step_info;
typedef struct ole_stepper ole_stepper;
void ole_step_opts_default(ole_step_opts *o);
/* the stepper at t = 0: the catenary in its static equilibrium, every head at z = 0 (static); m must outlive it */
int ole_step_open(const ole_model *m, const ole_step_opts *o, ole_stepper **out, char *err, size_t errlen);
void ole_step_free(ole_stepper *st);
void ole_step_get_info(const ole_stepper *st, ole_step_info *info);
/* one step t -> t + dt: in[p], out[p] for every pantograph p; OLE_ENUM with when and where on a numerical failure
 * (the stepper then stays at t), OLE_EINPUT for a bad mode or value */
int ole_step(ole_stepper *st, const ole_head_in *in, ole_head_out *out, char *err, size_t errlen);
/* the time reached (s) and the steps taken */
double ole_step_time_s(const ole_stepper *st);
long ole_step_count(const ole_stepper *st);
/* the work so far: active-set passes (each: the catenary's two sweeps) and band (re)factorizations (a dropper
 * slackened or tautened: the rows from its DOF on) */
void ole_step_counters(const ole_stepper *st, long *passes, long *factorizations);

/* ---------------------------------------------------------------- handles (src/api/handle.c)
 * The library through opaque handles, "KEY=VALUE" text and flat arrays, for bindings that cannot
 * mirror the structs above (Python's ctypes: python/olesim, docs/python.md).  The functions that open
 * a handle return OLE_OK and set *out, or an OLE_E* code with a message in err (*out NULL).  Whoever opens a handle frees it; the strings
 * and arrays a handle returns are its own and live as long as it.  A run handle made from a model
 * handle needs that model handle alive; one made from a case handle owns its model. */
/* OLESIM_VERSION of the library (a binding checks it against its own) */
const char *ole_version(void);
typedef struct ole_hmodel ole_hmodel;   /* a model file read, its keys set, built as every run's (ole_model_build) */
typedef struct ole_hrun ole_hrun;       /* a post-processed run (ole_run_model) */
typedef struct ole_hcase ole_hcase;     /* a validation case file */

/* model file path with n_sets "KEY=VALUE" overrides in order, its first n_panto pantographs (0: all) */
int ole_hmodel_open(const char *path, const char *const *sets, int n_sets, int n_panto, ole_hmodel **out, char *err,
                    size_t errlen);
void ole_hmodel_free(ole_hmodel *h);
/* JSON: name, path, speed_kmh, integrator, window_m, pantographs, spans, unknowns, line_m, wave_speed_m_s,
 * mast_x_m [..], dropper_x_m [..] (the droppers present) */
const char *ole_hmodel_info(const ole_hmodel *h);
/* a run with the n_opts "KEY=VALUE" options, each as olesim run's option of that meaning (the defaults are
 * run's, but no modes cache): speed_kmh, integrator (ida | newmark | cvode), reduction (none | modal), modes,
 * fmax_hz, static_correction_m (--static-correction), modal_static (0: --no-static-correction), modes_cache
 * (a folder), modes_cache_max (SIZE), rtol, atol_m, all_forces (0 | 1), allow_short_window (0 | 1),
 * snapshots (X,X,...); an unknown key is OLE_EINPUT */
int ole_hrun_new(const ole_hmodel *h, const char *const *opts, int n_opts, ole_hrun **out, char *err, size_t errlen);
void ole_hrun_free(ole_hrun *r);
/* summary.json of the run, as olesim run writes it */
const char *ole_hrun_summary(const ole_hrun *r);
/* a recorded quantity as a rows x cols row-major array (NULL: no such name): t_s (1 x samples); x_m, force_N,
 * force_filtered_N, head_m, head_filtered_m, wire_m (pantographs x samples); uplift_m, support_N, arm_N
 * (masts x samples); mast_x_m (1 x masts); dropper_N (droppers present x samples); dropper_x_m (1 x droppers
 * present); events (events x 4: t_s, x_m, kind OLE_EV_*, index); case_values (1 x OLE_NQ, ole_case_values) */
const double *ole_hrun_array(const ole_hrun *r, const char *name, int *rows, long *cols);
/* the names ole_hrun_array knows, comma-separated */
const char *ole_hrun_arrays(void);
/* the run's folder as olesim run writes it, without the plots (an earlier run's files there removed first) */
int ole_hrun_write(const ole_hrun *r, const char *dir, char *err, size_t errlen);

int ole_hcase_open(const char *path, ole_hcase **out, char *err, size_t errlen);
void ole_hcase_free(ole_hcase *c);
/* JSON: name, model (resolved), speed_kmh, sets [..], measured (the record's file or null), bands { QUANTITY: [min, max]
 * or null } */
const char *ole_hcase_info(const ole_hcase *c);
/* the case run as olesim validate runs it (its model with its keys, then the n_sets given; its speed; the options as
 * ole_hrun_new's), with its verdict */
int ole_hcase_run(const ole_hcase *c, const char *const *sets, int n_sets, const char *const *opts, int n_opts,
                  ole_hrun **out, char *err, size_t errlen);
/* a case run's verdict, JSON as a case of olesim validate --json: name, speed_kmh, rows [{ quantity, value, min, max, pass }
 * (a measured record's: also measured, diff_pct, assessed)], contact_range_mm or the alignments, pass; NULL for a plain run */
const char *ole_hrun_verdict(const ole_hrun *r);

#endif
