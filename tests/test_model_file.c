/* test_model_file.c: the YAML tree (src/input/yaml_tree.c) and the model file reader
 * (src/input/model_file.c): the EN 50318:2002 reference model gives the numbers of
 * docs/en50318-2002.md, --set overrides work, and a table of bad inputs
 * each fails with OLE_EINPUT and a message naming the file, the line and the field. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "test.h"

#define REF_MODEL "models/en50318_2002.yaml"

/* text -> a fresh temporary file; its path in path[64] (mkstemp) */
static int write_tmp(const char *text, size_t len, char path[64])
{
    strcpy(path, "/tmp/olesim_model_XXXXXX");
    int fd = mkstemp(path);
    if (fd < 0) return -1;
    size_t done = 0;
    while (done < len) {
        ssize_t w = write(fd, text + done, len - done);
        if (w <= 0) break;
        done += (size_t)w;
    }
    close(fd);
    return done == len ? 0 : -1;
}

/* load a model text through a temporary file, with optional --set assignments */
static int load_text(const char *text, const char *const *sets, int n_sets, ole_desc *d, char *err, char path[64])
{
    if (write_tmp(text, strlen(text), path)) return -1;
    int rc = ole_desc_load(path, sets, n_sets, d, err, OLE_ERRLEN);
    unlink(path);
    return rc;
}

/* a small valid model, one line per macro (line numbers in the comments) */
#define CAT  "catenary:\n"                                                           /* 1 */
#define ENC  "  encumbrance_m: 1.2\n"                                                /* 2 */
#define SPAN "  spans: [{length_m: 60, droppers_m: [10, 30, 50]}]\n"                 /* 3 */
#define CW   "  contact_wire: {tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}\n"    /* 4 */
#define MW   "  messenger_wire: {tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}\n"  /* 5 */
#define DROP "  droppers: {stiffness_N_m: 1.0e5}\n"                                   /* 6 */
#define PAN  "pantographs: [{masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90]," \
             " contact_stiffness_N_m: 5.0e4}]\n"                                      /* 7 */
#define SIM  "simulation: {speed_kmh: 250}\n"                                         /* 8 */
#define CATB CAT ENC SPAN CW MW DROP
#define BASE CATB PAN SIM
#define SPANS(s) CAT ENC "  spans: [" s "]\n" CW MW DROP PAN SIM                     /* s on line 3 */
#define PANTO(p) CATB "pantographs: [{masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], " \
                 "damping_Ns_m: [10, 90], contact_stiffness_N_m: 5.0e4, " p "}]\n" SIM  /* p on line 7 */
#define SIMU(s)  CATB PAN "simulation: {speed_kmh: 250, " s "}\n"                    /* s on line 8 */
#define P1  "{masses_kg: [7], stiffness_N_m: [1], damping_Ns_m: [1], contact_stiffness_N_m: 1}"
#define B10 "[[[[[[[[[["
#define E10 "]]]]]]]]]]"
#define HUGE_FILE "<a file of 17 MiB>"
#define NO_FILE "<a file that does not exist>"

TEST(model_reference_en50318)
{
    ole_desc d;
    char err[OLE_ERRLEN] = "";
    int rc = ole_desc_load(REF_MODEL, NULL, 0, &d, err, sizeof err);
    CHECK(rc == OLE_OK);
    if (rc) { printf("    %s\n", err); return; }
    static const double x_m[9] = { 5, 10.5, 17, 23.5, 30, 36.5, 43, 49.5, 55 };
    CHECK(!strcmp(d.name, "en50318-2002"));
    CHECK(!strcmp(d.path, REF_MODEL));
    CHECK(d.n_spans == 10);
    CHECK_CLOSE(ole_desc_line_length(&d), 600.0, 1e-9);
    for (int s = 0; s < d.n_spans; s++) {
        CHECK_CLOSE(d.spans[s].length_m, 60.0, 0);
        CHECK_CLOSE(d.spans[s].mast_height_m, 6.5, 0);
        CHECK(d.spans[s].n_droppers == 9);
        for (int k = 0; k < 9; k++) {
            CHECK_CLOSE(d.spans[s].dropper_x_m[k], x_m[k], 0);
            CHECK_CLOSE(d.spans[s].presag_m[k], 0.0, 0);
            CHECK(isnan(d.spans[s].dropper_len_m[k]) && !d.spans[s].dropper_missing[k]);
        }
    }
    CHECK_CLOSE(d.last_mast_height_m, 6.5, 0);
    CHECK_CLOSE(d.encumbrance_m, 1.2, 0);
    CHECK_CLOSE(d.contact.tension_N, 20000, 0);
    CHECK_CLOSE(d.contact.mass_kg_m, 1.35, 0);
    CHECK_CLOSE(d.contact.EI_Nm2, 195, 0);
    CHECK_CLOSE(d.messenger.tension_N, 16000, 0);
    CHECK_CLOSE(d.messenger.mass_kg_m, 1.07, 0);
    CHECK_CLOSE(d.messenger.EI_Nm2, 100, 0);
    CHECK_CLOSE(d.dropper_stiffness_N_m, 1e5, 0);
    CHECK(d.dropper_mass_kg_m == 0 && d.clamp_contact_kg == 0 && d.clamp_messenger_kg == 0);
    CHECK_CLOSE(d.steady_arm_mass_kg, 1.0, 0);
    CHECK(d.steady_arm_stiffness_N_m == 0 && d.messenger_support_stiffness_N_m == 0 && d.n_masses == 0);
    CHECK_CLOSE(d.rayleigh_alpha_1_s, 0.0125, 0);
    CHECK_CLOSE(d.rayleigh_beta_s, 1e-4, 0);
    CHECK_CLOSE(d.gravity_m_s2, 9.81, 0);
    CHECK(d.n_panto == 1);
    const ole_panto_def *p = &d.panto[0];
    CHECK(p->n_masses == 2);
    CHECK(p->mass_kg[0] == 7.2 && p->mass_kg[1] == 15.0);
    CHECK(p->k_N_m[0] == 4200 && p->k_N_m[1] == 50);
    CHECK(p->c_Ns_m[0] == 10 && p->c_Ns_m[1] == 90);
    CHECK_CLOSE(p->static_force_N, 120, 0);
    CHECK(p->static_force_mass == 1 && p->aero_coeff_Ns2_m2 == 0 && p->offset_m == 0);
    CHECK_CLOSE(p->contact_stiffness_N_m, 5e4, 0);
    CHECK_CLOSE(d.speed_kmh, 250, 0);
    CHECK(d.start_x_m == 0 && isnan(d.end_x_m));
    CHECK_CLOSE(d.sample_hz, 1000, 0);
    CHECK(d.window_m[0] == 240 && d.window_m[1] == 360);
    CHECK(d.filter == OLE_FILTER_FFT && d.integrator == OLE_INT_IDA);
    CHECK_CLOSE(d.cutoff_hz, 20, 0);
    CHECK_CLOSE(d.element_max_m, 0.25, 0);
    CHECK_CLOSE(d.rtol, 1e-5, 0);
    CHECK_CLOSE(d.atol_m, 1e-7, 0);
    CHECK_CLOSE(d.newmark_dt_s, 1e-3, 0);
    CHECK(d.hht_alpha == 0);
    ole_desc_free(&d);
    CHECK(d.spans == NULL && d.n_spans == 0);
    ole_desc_free(&d);   /* a second free is harmless */
}

TEST(model_set_overrides)
{
    ole_desc d;
    char err[OLE_ERRLEN] = "";
    const char *sets[] = { "simulation.speed_kmh=300",                 /* scalar */
                           "catenary.spans.0.droppers_m=[10, 20, 30]", /* sequence, in every repeated span */
                           "catenary.spans.0.presag_mm=[1, 2, 3]",
                           "pantographs.0.masses_kg.1=20",             /* one item of a sequence */
                           "simulation.end_x_m=500",                   /* a key the file lacks */
                           "catenary.messenger_support={type: spring, stiffness_N_m: 5.0e5}" };
    int rc = ole_desc_load(REF_MODEL, sets, 6, &d, err, sizeof err);
    CHECK(rc == OLE_OK);
    if (rc) { printf("    %s\n", err); return; }
    CHECK_CLOSE(d.speed_kmh, 300, 0);
    CHECK(d.n_spans == 10 && d.spans[9].n_droppers == 3);
    CHECK(d.spans[9].dropper_x_m[1] == 20 && d.spans[9].dropper_x_m[2] == 30);
    CHECK_CLOSE(d.spans[4].presag_m[2], 0.003, 1e-15);
    CHECK(d.panto[0].mass_kg[0] == 7.2 && d.panto[0].mass_kg[1] == 20);
    CHECK_CLOSE(d.end_x_m, 500, 0);
    CHECK_CLOSE(d.messenger_support_stiffness_N_m, 5e5, 0);
    ole_desc_free(&d);

    /* a misspelt or invented key from --set is refused by the description, saying so */
    const char *typo[] = { "simulation.speed=300" };
    CHECK(ole_desc_load(REF_MODEL, typo, 1, &d, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, "--set: simulation.speed: unknown key") != NULL);
    CHECK(strstr(err, "did you mean 'speed_kmh'?") != NULL);
    CHECK(d.spans == NULL);
    /* a set that makes the file's own values inconsistent: 4 spans, window up to 360 m */
    const char *shorter[] = { "catenary.spans.0.repeat=4" };
    CHECK(ole_desc_load(REF_MODEL, shorter, 1, &d, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, REF_MODEL ":") == err && strstr(err, ": simulation.window_m[1]: must be >= 0 and <= 240") != NULL);
}

TEST(model_defaults_and_features)
{
    ole_desc d;
    char err[OLE_ERRLEN] = "", path[64];
    int rc = load_text(BASE, NULL, 0, &d, err, path);
    CHECK(rc == OLE_OK);
    if (rc) { printf("    %s\n", err); return; }
    CHECK(!strcmp(d.name, strrchr(path, '/') + 1));   /* no name: the file's base name */
    CHECK(d.n_spans == 1 && d.spans[0].mast_height_m == 6.5 && d.last_mast_height_m == 6.5);
    CHECK(d.gravity_m_s2 == 9.81 && d.sample_hz == 1000 && d.cutoff_hz == 20 && d.element_max_m == 0.25);
    CHECK(d.rtol == 1e-5 && d.atol_m == 1e-7 && d.filter == OLE_FILTER_FFT && d.integrator == OLE_INT_IDA);
    CHECK(d.newmark_dt_s == 1e-3 && d.hht_alpha == 0);   /* the defaults */
    CHECK(d.window_m[0] == 0 && d.window_m[1] == 60 && isnan(d.end_x_m) && d.start_x_m == 0);
    CHECK(d.panto[0].static_force_mass == 1 && d.panto[0].aero_mass == 0 && d.panto[0].static_force_N == 0);
    CHECK(d.steady_arm_mass_kg == 0 && d.rayleigh_alpha_1_s == 0 && d.rayleigh_beta_s == 0);
    ole_desc_free(&d);

    const char *text =
        "name: features\n"
        "catenary:\n"
        "  encumbrance_m: 1.6\n"
        "  mast_height_m: 7.0\n"
        "  last_mast_height_m: 7.4\n"
        "  spans:\n"
        "    - {length_m: 50, droppers_m: [5, 25, 45], presag_ratio: 0.001}\n"
        "    - {repeat: 2, length_m: 40, mast_height_m: 7.2, droppers_m: [10, 30]}\n"
        "  contact_wire: {tension_N: 16500, mass_kg_m: 1.07, youngs_modulus_Pa: 1.17e11, area_m2: 1.2e-4}\n"
        "  messenger_wire: {tension_N: 13000, mass_kg_m: 0.6, EI_Nm2: 0}\n"
        "  droppers: {stiffness_N_m: 1.26e6, mass_kg_m: 0.093, clamp_contact_kg: 0.15, clamp_messenger_kg: 0.15}\n"
        "  messenger_support: {type: fixed}\n"
        "  masses: [{wire: messenger, x_m: 130, mass_kg: 0.5}, {wire: contact, x_m: 60, mass_kg: 12, stiffness_N_m: 800}]\n"
        "faults:\n"
        "  - {type: missing_dropper, span: 3, dropper: 2}\n"
        "  - {type: dropper_length, span: 1, dropper: 3, length_m: 1.05}\n"
        "pantographs:\n"
        "  - {masses_kg: [6, 9, 7.5], stiffness_N_m: [160, 15500, 7000], damping_Ns_m: [0, 0, 0],\n"
        "     static_force_mass: 0, aero_coeff_Ns2_m2: 0.013, aero_mass: 2, contact_stiffness_N_m: 5.0e4}\n"
        "  - {masses_kg: [6], stiffness_N_m: [160], damping_Ns_m: [1], contact_stiffness_N_m: 5.0e4, offset_m: 100}\n"
        "simulation: {speed_kmh: 185, start_x_m: 10, end_x_m: 120, sample_hz: 200, filter: butterworth,\n"
        "             cutoff_hz: 20, integrator: newmark}\n";
    rc = load_text(text, NULL, 0, &d, err, path);
    CHECK(rc == OLE_OK);
    if (rc) { printf("    %s\n", err); return; }
    CHECK(!strcmp(d.name, "features") && d.n_spans == 3);
    CHECK_CLOSE(ole_desc_line_length(&d), 130.0, 1e-12);
    CHECK(d.spans[0].mast_height_m == 7.0 && d.spans[1].mast_height_m == 7.2 && d.spans[2].mast_height_m == 7.2);
    CHECK(d.last_mast_height_m == 7.4 && d.spans[2].n_droppers == 2);
    /* parabola: sag(x) = 4 r L (x/L)(1 - x/L); mid-span r L = 50 mm */
    CHECK_CLOSE(d.spans[0].presag_m[1], 0.05, 1e-15);
    CHECK_CLOSE(d.spans[0].presag_m[0], 4 * 0.001 * 50 * 0.1 * 0.9, 1e-15);
    CHECK(d.spans[1].presag_m[0] == 0);
    /* solid round section: EI = E A^2 / (4 pi) */
    CHECK_CLOSE(d.contact.EI_Nm2, 1.17e11 * 1.2e-4 * 1.2e-4 / (4 * 3.14159265358979323846), 1e-9);
    CHECK(d.messenger.EI_Nm2 == 0 && d.dropper_mass_kg_m == 0.093 && d.clamp_messenger_kg == 0.15);
    CHECK(d.n_masses == 2 && d.masses[0].wire == OLE_WIRE_MESSENGER && d.masses[0].x_m == 130);
    CHECK(d.masses[0].stiffness_N_m == 0 && d.masses[1].wire == OLE_WIRE_CONTACT && d.masses[1].stiffness_N_m == 800);
    CHECK(d.spans[2].dropper_missing[1] == 1 && d.spans[1].dropper_missing[1] == 0);
    CHECK_CLOSE(d.spans[0].dropper_len_m[2], 1.05, 0);
    CHECK(isnan(d.spans[0].dropper_len_m[1]));
    CHECK(d.n_panto == 2 && d.panto[0].n_masses == 3 && d.panto[0].static_force_mass == 0);
    CHECK(d.panto[0].aero_mass == 2 && d.panto[1].static_force_mass == 0 && d.panto[1].offset_m == 100);
    CHECK(d.start_x_m == 10 && d.end_x_m == 120 && d.sample_hz == 200);
    CHECK(d.filter == OLE_FILTER_BUTTER && d.integrator == OLE_INT_NEWMARK);
    ole_desc_free(&d);
}

TEST(yaml_tree_lines_and_set)
{
    char err[OLE_ERRLEN] = "";
    ole_ynode *r = ole_yaml_parse_string("a: 1\nb:\n  - x\n  - {c: [1, 2]}\n", "t.yaml", err, sizeof err);
    CHECK(r != NULL);
    if (!r) { printf("    %s\n", err); return; }
    const ole_ynode *b = ole_ymap_get(r, "b");
    CHECK(r->kind == OLE_YMAP && r->n == 2 && r->line == 1);
    CHECK(b && b->kind == OLE_YSEQ && b->n == 2 && b->line == 3 && b->used);
    CHECK(b && b->items[1]->kind == OLE_YMAP && b->items[1]->line == 4);
    CHECK(!strcmp(ole_ymap_get(r, "a")->scalar, "1") && ole_ymap_get(r, "zz") == NULL);
    CHECK(ole_yaml_set(r, "b.1.c=[3, 4, 5]", err, sizeof err) == 0);
    const ole_ynode *c = ole_ymap_get(b->items[1], "c");
    CHECK(c && c->kind == OLE_YSEQ && c->n == 3 && c->line == 0 && !strcmp(c->items[2]->scalar, "5"));
    CHECK(ole_yaml_set(r, "b.0=y", err, sizeof err) == 0 && !strcmp(b->items[0]->scalar, "y"));
    CHECK(ole_yaml_set(r, "new.deep.key=250", err, sizeof err) == 0);
    const ole_ynode *k = ole_ymap_get(ole_ymap_get(ole_ymap_get(r, "new"), "deep"), "key");
    CHECK(k && k->kind == OLE_YSCALAR && !strcmp(k->scalar, "250") && k->line == 0);
    CHECK(ole_yaml_set(r, "b.2=1", err, sizeof err) == OLE_EINPUT && strstr(err, "--set KEY=VALUE:") == err);
    CHECK(ole_yaml_set(r, "a.x=1", err, sizeof err) == OLE_EINPUT && strstr(err, "'a' is a scalar"));
    CHECK(ole_yaml_set(r, "b.x=1", err, sizeof err) == OLE_EINPUT && strstr(err, "is not an index"));
    CHECK(r->n == 3);   /* failed sets leave the tree as it was */
    ole_yaml_free(r);
    CHECK(ole_yaml_parse_string("a: [1,\n", "t.yaml", err, sizeof err) == NULL && strstr(err, "t.yaml:") == err);
}

typedef struct {
    const char *yaml;   /* model text, or HUGE_FILE / NO_FILE */
    const char *set;    /* one --set assignment, or NULL */
    int line;           /* > 0: "FILE:LINE: head"; -1: "FILE: head"; 0: the message starts with head */
    const char *head;   /* field path (or the start of the message) */
    const char *what;   /* a substring of the rest */
} bad_row;

static const bad_row bad_rows[] = {
    /* syntax, structure, file */
    { "catenary:\n  encumbrance_m: 1.2\n   spans: x\n", NULL, 3, "invalid YAML", "mapping values are not allowed" },
    { "catenary: {a: [1, 2}\n", NULL, 1, "invalid YAML", "did not find expected" },
    { "catenary:\n\tencumbrance_m: 1.2\n", NULL, 2, "invalid YAML", "cannot start any token" },
    { "", NULL, 1, "the model must be a YAML mapping", "" },
    { "# nothing but a comment\n", NULL, 1, "the model must be a YAML mapping", "" },
    { "- 1\n- 2\n", NULL, 1, "the model must be a YAML mapping", "" },
    { "name: a\n---\nname: b\n", NULL, 2, "only one YAML document", "" },
    { CAT ENC ENC SPAN CW MW DROP PAN SIM, NULL, 3, "catenary.encumbrance_m", "duplicate key (first at line 2)" },
    { CAT ENC SPAN "  contact_wire: &w {tension_N: 2.0e4, mass_kg_m: 1.35, EI_Nm2: 195}\n  messenger_wire: *w\n"
      DROP PAN SIM, NULL, 5, "catenary.messenger_wire", "aliases (*name) are not supported" },
    { "? [a, b]\n: 1\n", NULL, 1, "a mapping key must be a scalar", "" },
    { "a: " B10 B10 B10 B10 B10 B10 B10 E10 E10 E10 E10 E10 E10 E10 "\n", NULL, 1, "nesting deeper than 64", "" },
    { HUGE_FILE, NULL, -1, "too large", "16 MiB" },
    { NO_FILE, NULL, -1, "cannot read", "No such file" },
    /* unknown and missing keys */
    { BASE "simulaton: {speed_kmh: 250}\n", NULL, 9, "simulaton", "unknown key (did you mean 'simulation'?)" },
    { SPANS("{lenght_m: 60, droppers_m: [10, 30, 50]}"), NULL, 3, "catenary.spans[0].lenght_m", "did you mean 'length_m'?" },
    { CATB "  foo: 1\n" PAN SIM, NULL, 7, "catenary.foo", "unknown key (known here: encumbrance_m, " },
    { CAT SPAN CW MW DROP PAN SIM, NULL, 2, "catenary.encumbrance_m", "missing required key" },
    { CATB PAN, NULL, 1, "simulation", "missing required key" },
    { SPANS("{length_m: 60}"), NULL, 3, "catenary.spans[0].droppers_m", "missing required key" },
    { CAT ENC SPAN "  contact_wire: {tension_N: 2.0e4, mass_kg_m: 1.35}\n" MW DROP PAN SIM, NULL, 4,
      "catenary.contact_wire.EI_Nm2", "missing required key (or give youngs_modulus_Pa and area_m2)" },
    { CAT ENC SPAN "  contact_wire: {tension_N: 2.0e4, mass_kg_m: 1.35, youngs_modulus_Pa: 1.2e11}\n" MW DROP PAN SIM,
      NULL, 4, "catenary.contact_wire.area_m2", "missing required key" },
    { CATB "pantographs: [{masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90]}]\n" SIM, NULL, 7,
      "pantographs[0].contact_stiffness_N_m", "missing required key" },
    { CATB PAN "simulation: {sample_hz: 1000}\n", NULL, 8, "simulation.speed_kmh", "missing required key" },
    /* wrong types, not numbers, non-finite numbers */
    { CAT ENC SPAN "  contact_wire: 20000\n" MW DROP PAN SIM, NULL, 4, "catenary.contact_wire", "expected a mapping, got '20000'" },
    { SPANS("{length_m: {a: 1}, droppers_m: [10]}"), NULL, 3, "catenary.spans[0].length_m", "expected a number, got a mapping" },
    { CAT ENC "  spans: 60\n" CW MW DROP PAN SIM, NULL, 3, "catenary.spans", "expected a sequence of spans, got '60'" },
    { "name: {a: 1}\n" BASE, NULL, 1, "name", "expected a name, got a mapping" },
    { CAT ENC SPAN "  contact_wire: {tension_N: 20kN, mass_kg_m: 1.35, EI_Nm2: 195}\n" MW DROP PAN SIM, NULL, 4,
      "catenary.contact_wire.tension_N", "expected a number, got '20kN'" },
    { CAT "  encumbrance_m:\n" SPAN CW MW DROP PAN SIM, NULL, 2, "catenary.encumbrance_m", "got an empty value" },
    { CAT ENC SPAN CW "  messenger_wire: {tension_N: 16000, mass_kg_m: .nan, EI_Nm2: 100}\n" DROP PAN SIM, NULL, 5,
      "catenary.messenger_wire.mass_kg_m", "must be a finite number, got '.nan'" },
    { CAT ENC SPAN CW MW "  droppers: {stiffness_N_m: 1e999}\n" PAN SIM, NULL, 6, "catenary.droppers.stiffness_N_m",
      "must be a finite number, got '1e999'" },
    { CAT "  encumbrance_m: -.inf\n" SPAN CW MW DROP PAN SIM, NULL, 2, "catenary.encumbrance_m", "must be a finite number" },
    /* out of physical range */
    { CAT ENC SPAN "  contact_wire: {tension_N: -5, mass_kg_m: 1.35, EI_Nm2: 195}\n" MW DROP PAN SIM, NULL, 4,
      "catenary.contact_wire.tension_N", "must be > 0 and <= 1e+06, got -5" },
    { SPANS("{length_m: 1500, droppers_m: [10]}"), NULL, 3, "catenary.spans[0].length_m", "must be > 0 and <= 1000, got 1500" },
    { CATB "  damping: {alpha_1_s: -1}\n" PAN SIM, NULL, 7, "catenary.damping.alpha_1_s", "must be >= 0, got -1" },
    { SPANS("{repeat: 0, length_m: 60, droppers_m: [10]}"), NULL, 3, "catenary.spans[0].repeat", "must be >= 1" },
    { SPANS("{repeat: 2.5, length_m: 60, droppers_m: [10]}"), NULL, 3, "catenary.spans[0].repeat", "must be an integer" },
    { SPANS("{repeat: 60000, length_m: 60, droppers_m: [10]}, {repeat: 60000, length_m: 60, droppers_m: [10]}"), NULL, 3,
      "catenary.spans[1]", "makes 120000 spans in all, more than 100000" },
    { SPANS(""), NULL, 3, "catenary.spans", "must list at least one span" },
    { SIMU("speed_kmh: 0"), NULL, 8, "simulation.speed_kmh", "duplicate key (first at line 8)" },
    { CATB PAN "simulation: {speed_kmh: 0}\n", NULL, 8, "simulation.speed_kmh", "must be > 0 and <= 1000, got 0" },
    { SIMU("rtol: 0.5"), NULL, 8, "simulation.rtol", "must be > 0 and < 0.1, got 0.5" },
    { SIMU("newmark_dt_s: 0"), NULL, 8, "simulation.newmark_dt_s", "must be > 0 and <= 0.1, got 0" },
    { SIMU("hht_alpha: 0.1"), NULL, 8, "simulation.hht_alpha", "(HHT: -1/3 to 0), got 0.1" },
    { SIMU("filter: kalman"), NULL, 8, "simulation.filter", "must be one of fft, butterworth, got 'kalman'" },
    /* inconsistent geometry */
    { SPANS("{length_m: 60, droppers_m: [10, 30, 70]}"), NULL, 3, "catenary.spans[0].droppers_m[2]",
      "must be > 0 and < 60 (strictly inside the span" },
    { SPANS("{length_m: 60, droppers_m: [0, 30]}"), NULL, 3, "catenary.spans[0].droppers_m[0]", "must be > 0 and < 60" },
    { SPANS("{length_m: 60, droppers_m: [10, 50, 30]}"), NULL, 3, "catenary.spans[0].droppers_m[2]",
      "must be greater than the dropper before it (50 m)" },
    { SPANS("{length_m: 60, contact_height_m: 6.5, droppers_m: [10]}"), NULL, 3, "catenary.spans[0].contact_height_m",
      "must be < 6.5 (below the messenger's support height, 6.5 m at this mast), got 6.5" },
    { BASE, "catenary.last_contact_height_m=7", 0, "--set: catenary.last_contact_height_m", "must be < 6.5" },
    { SPANS("{length_m: 60, droppers_m: [10, 30, 50], presag_mm: [0, 10]}"), NULL, 3, "catenary.spans[0].presag_mm",
      "has 2 values, droppers_m has 3" },
    { SPANS("{length_m: 60, droppers_m: [10, 30, 50], presag_mm: [0, 0, 0], presag_ratio: 0.001}"), NULL, 3,
      "catenary.spans[0].presag_ratio", "exclusive with presag_mm" },
    { SPANS("{length_m: 60, droppers_m: [10, 30, 50], presag_mm: [0, 2000, 0]}"), NULL, 3,
      "catenary.spans[0].presag_mm[1]", "must be >= -1000 and <= 1000, got 2000" },
    { CAT ENC SPAN "  contact_wire: {tension_N: 2.0e4, mass_kg_m: 1.35, EI_Nm2: 195, youngs_modulus_Pa: 1.2e11, "
      "area_m2: 1.2e-4}\n" MW DROP PAN SIM, NULL, 4, "catenary.contact_wire", "both given" },
    { CATB "  messenger_support: {type: spring}\n" PAN SIM, NULL, 7, "catenary.messenger_support.stiffness_N_m",
      "missing required key" },
    { CATB "  messenger_support: {type: rigid}\n" PAN SIM, NULL, 7, "catenary.messenger_support.type",
      "must be one of fixed, spring" },
    { CATB "  masses: [{wire: contact, x_m: 70, mass_kg: 0.5}]\n" PAN SIM, NULL, 7, "catenary.masses[0].x_m",
      "must be >= 0 and <= 60 (on the line" },
    { CATB "  masses: [{wire: feeder, x_m: 7, mass_kg: 0.5}]\n" PAN SIM, NULL, 7, "catenary.masses[0].wire",
      "must be one of contact, messenger" },
    { CATB "  masses: [{wire: contact, x_m: 7, mass_kg: 0.5, stiffness_N_m: -1}]\n" PAN SIM, NULL, 7,
      "catenary.masses[0].stiffness_N_m", "must be >= 0" },
    { BASE "faults: [{type: missing_dropper, span: 2, dropper: 1}]\n", NULL, 9, "faults[0].span",
      "must be >= 1 and <= 1 (the number of spans), got 2" },
    { BASE "faults: [{type: missing_dropper, span: 1, dropper: 4}]\n", NULL, 9, "faults[0].dropper",
      "<= 3 (the number of droppers in span 1), got 4" },
    { BASE "faults: [{type: broken, span: 1, dropper: 1}]\n", NULL, 9, "faults[0].type",
      "must be one of missing_dropper, dropper_length" },
    { BASE "faults: [{type: dropper_length, span: 1, dropper: 1}]\n", NULL, 9, "faults[0].length_m", "missing required key" },
    { PANTO("offset_m: 100"), NULL, 7, "pantographs[0].offset_m", "must be >= 0 and < 60 (shorter than the line)" },
    { PANTO("static_force_mass: 2"), NULL, 7, "pantographs[0].static_force_mass", "<= 1 (an index into masses_kg)" },
    { PANTO("aero_mass: -1"), NULL, 7, "pantographs[0].aero_mass", "must be >= 0 and <= 1" },
    { CATB "pantographs: [{masses_kg: [7.2, 15], stiffness_N_m: [4200], damping_Ns_m: [10, 90], "
      "contact_stiffness_N_m: 5.0e4}]\n" SIM, NULL, 7, "pantographs[0].stiffness_N_m", "has 1 values, masses_kg has 2" },
    { CATB "pantographs: [{masses_kg: [7.2, 0], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90], "
      "contact_stiffness_N_m: 5.0e4}]\n" SIM, NULL, 7, "pantographs[0].masses_kg[1]", "must be > 0, got 0" },
    { CATB "pantographs: [" P1 "," P1 "," P1 "," P1 "," P1 "," P1 "," P1 "," P1 "," P1 "]\n" SIM, NULL, 7,
      "pantographs", "has 9 items, at most 8 allowed" },
    { SIMU("window_m: [0, 100]"), NULL, 8, "simulation.window_m[1]", "must be >= 0 and <= 60 (inside the line)" },
    { SIMU("window_m: [40, 20]"), NULL, 8, "simulation.window_m[1]", "must be greater than window_m[0] (40 m)" },
    { SIMU("window_m: [10, 20, 30]"), NULL, 8, "simulation.window_m", "must have 2 values, got 3" },
    { SIMU("sample_hz: 100, cutoff_hz: 60"), NULL, 8, "simulation.cutoff_hz", "must be > 0 and < 50 (below sample_hz/2)" },
    { SIMU("start_x_m: 30, end_x_m: 20"), NULL, 8, "simulation.end_x_m", "must be > 30 and <= 60" },
    { SIMU("start_x_m: 60"), NULL, 8, "simulation.start_x_m", "must be >= 0 and < 60 (inside the line)" },
    /* contact-wire height irregularities (catenary.irregularities, line 7) and dropper stiffness forms */
#define IRR(t) CATB "  irregularities: " t "\n" PAN SIM
    { IRR("{x_m: [10, 20, 30], height_mm: [0, 5]}"), NULL, 7, "catenary.irregularities.height_mm",
      "has 2 values, x_m has 3: give one height per point" },
    { IRR("{x_m: [10, 30, 20], height_mm: [0, 5, 0]}"), NULL, 7, "catenary.irregularities.x_m[2]",
      "must be greater than the point before it (30 m)" },
    { IRR("{x_m: [10, 10], height_mm: [0, 5]}"), NULL, 7, "catenary.irregularities.x_m[1]",
      "must be greater than the point before it (10 m)" },
    { IRR("{x_m: [10, 20], height_mm: [0, .nan]}"), NULL, 7, "catenary.irregularities.height_mm[1]",
      "must be a finite number, got '.nan'" },
    { IRR("{x_m: [10, 1e999], height_mm: [0, 1]}"), NULL, 7, "catenary.irregularities.x_m[1]", "must be a finite number" },
    { IRR("{x_m: [10, 70], height_mm: [0, 5]}"), NULL, 7, "catenary.irregularities.x_m[1]",
      "must be >= 0 and <= 60 (on the line, 0 to its length), got 70" },
    { IRR("{x_m: [-1, 10], height_mm: [0, 5]}"), NULL, 7, "catenary.irregularities.x_m[0]", "must be >= 0 and <= 60" },
    { IRR("{x_m: [10], height_mm: [5]}"), NULL, 7, "catenary.irregularities.x_m", "must have 2 to 100000 values, got 1" },
    { IRR("{x_m: [10, 20]}"), NULL, 7, "catenary.irregularities.height_mm", "missing required key" },
    { IRR("{x_m: [10, 20], height_m: [0, 1]}"), NULL, 7, "catenary.irregularities.height_m",
      "unknown key (did you mean 'height_mm'?)" },
    { IRR("[1, 2]"), NULL, 7, "catenary.irregularities", "expected a mapping, got a sequence" },
    { IRR("{x_m: 10, height_mm: [0, 1]}"), NULL, 7, "catenary.irregularities.x_m", "expected a sequence of numbers, got '10'" },
    { IRR("{x_m: [10, 20], height_mm: [0, 2000]}"), NULL, 7, "catenary.irregularities.height_mm[1]",
      "must be >= -1000 and <= 1000, got 2000" },
    { BASE, "catenary.irregularities={x_m: [5, 2], height_mm: [1, 1]}", 0, "--set: catenary.irregularities.x_m[1]",
      "must be greater than the point before it (5 m)" },
#undef IRR
    { CAT ENC SPAN CW MW "  droppers: {mass_kg_m: 0.1}\n" PAN SIM, NULL, 6, "catenary.droppers.stiffness_N_m",
      "missing required key (or give axial_stiffness_N)" },
    { CAT ENC SPAN CW MW "  droppers: {stiffness_N_m: 1.0e5, axial_stiffness_N: 2.0e5}\n" PAN SIM, NULL, 6,
      "catenary.droppers", "stiffness_N_m and axial_stiffness_N both given" },
    { CAT ENC SPAN CW MW "  droppers: {axial_stiffness_N: -5}\n" PAN SIM, NULL, 6, "catenary.droppers.axial_stiffness_N",
      "must be > 0, got -5" },
    /* bad --set */
    { BASE, "simulation.speed_kmh", 0, "--set KEY=VALUE:", "no '=' in 'simulation.speed_kmh'" },
    { BASE, "=5", 0, "--set KEY=VALUE:", "empty key" },
    { BASE, "catenary.spans.3.length_m=50", 0, "--set KEY=VALUE:", "'catenary.spans' has 1 items: index '3' is out of range" },
    { BASE, "catenary.encumbrance_m.x=1", 0, "--set KEY=VALUE:", "'catenary.encumbrance_m' is a scalar" },
    { BASE, "simulation.window_m=[1,", 0, "--set KEY=VALUE:", "bad value in 'simulation.window_m=[1,': invalid YAML" },
    { BASE, "catenary.foo=1", 0, "--set: catenary.foo", "unknown key" },
    { BASE, "catenary.spans[0].length_m=-5", 0, "--set: catenary.spans[0].length_m", "must be > 0" },
    { BASE, "catenary.spans.0.length_m=[1, 2]", 0, "--set: catenary.spans[0].length_m", "expected a number, got a sequence" },
    { BASE, "simulation.speed_kmh=2000", 0, "--set: simulation.speed_kmh", "must be > 0 and <= 1000, got 2000" },
};

/* the text of a row, written to a temporary file (or a path that cannot be read) */
static int row_file(const bad_row *r, char path[64])
{
    if (!strcmp(r->yaml, NO_FILE)) {
        if (write_tmp("", 0, path)) return -1;
        return unlink(path);
    }
    if (strcmp(r->yaml, HUGE_FILE)) return write_tmp(r->yaml, strlen(r->yaml), path);
    size_t n = (17u << 20);
    char *big = malloc(n);
    if (!big) return -1;
    for (size_t i = 0; i < n; i++) big[i] = i % 32 == 31 ? '\n' : '#';   /* valid YAML: comment lines */
    int rc = write_tmp(big, n, path);
    free(big);
    return rc;
}

TEST(model_bad_inputs_table)
{
    ole_desc d;
    char err[OLE_ERRLEN], want[OLE_ERRLEN], path[64];
    int rows = 0;
    CHECK(load_text(BASE, NULL, 0, &d, err, path) == OLE_OK);   /* each row fails for its own reason */
    ole_desc_free(&d);
    for (size_t i = 0; i < sizeof bad_rows / sizeof bad_rows[0]; i++) {
        const bad_row *r = &bad_rows[i];
        err[0] = '\0';
        if (row_file(r, path)) { CHECK(!"temporary file"); continue; }
        int rc = ole_desc_load(path, &r->set, r->set ? 1 : 0, &d, err, sizeof err);
        unlink(path);
        if (r->line > 0) snprintf(want, sizeof want, "%s:%d: %s", path, r->line, r->head);
        else snprintf(want, sizeof want, "%s: %s", path, r->head);   /* --set messages name the model too */
        int ok = rc == OLE_EINPUT && !strncmp(err, want, strlen(want)) && strstr(err + strlen(want), r->what)
              && d.spans == NULL && d.masses == NULL;
        CHECK(ok);
        if (!ok) printf("    row %zu: rc %d, message \"%s\"\n      wanted \"%s\" ... \"%s\"\n", i, rc, err, want, r->what);
        rows++;
    }
    NOTE("%d bad inputs rejected with the expected message", rows);
    CHECK(rows >= 30);
}
