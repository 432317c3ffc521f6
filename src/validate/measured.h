/* measured.h: EN 50318's second stage (validation against measurements on a
 * line): the measured section of a validation case, the measured record (CSV),
 * and its comparison with a run (src/validate/measured.c). */
#ifndef OLE_MEASURED_H
#define OLE_MEASURED_H
#include "olesim.h"

enum { OLE_COL_X, OLE_COL_F, OLE_COL_H, OLE_COL_T, OLE_NCOL };   /* x_m, force_N, height_m, t_s */
#define OLE_MAX_UPLIFT 64
/* the three criteria of the second stage, in this order */
enum { OLE_CR_STD, OLE_CR_UPLIFT, OLE_CR_RANGE, OLE_NCR };
extern const char *const ole_criterion_names[OLE_NCR];   /* std_N, uplift_max_mm, contact_range_mm */

typedef struct ole_measured {
    char file[1024];               /* the record, resolved relative to the case file */
    char col[OLE_NCOL][128];       /* header name of each column */
    int col_given[OLE_NCOL];       /* 1: named by the case (then it must exist) */
    double scale[OLE_NCOL];        /* multiplier to SI (m, N, m, s) */
    double offset_m;               /* added to the record's positions (after scaling) */
    double search_m;               /* alignment search distance, +- (m) */
    double tolerance_pct;          /* band: measured +- this percentage */
    int n_uplift;
    double uplift_x_m[OLE_MAX_UPLIFT], uplift_mm[OLE_MAX_UPLIFT];
    int uplift_line[OLE_MAX_UPLIFT];
    char uplift_file[1024];        /* optional: uplift against time per support (CSV), "" = none */
    char case_path[1024];
} ole_measured;

/* the case's keys measured:, tolerance_pct: (node may be NULL); returns an allocated
 * description or NULL with a message naming the case file, line and field */
ole_measured *ole_measured_parse(const char *case_path, const ole_ynode *meas, const ole_ynode *tol,
                                 char *err, size_t errlen);

typedef struct {
    size_t n;
    double *x_m, *force_N, *height_m;   /* height_m NULL when the record has none */
} ole_record_data;

/* read and check the record against the model it is compared with (window, speed,
 * filter), and the uplift file if any (its maxima join md's uplift list): every error
 * names the file, the line and the column (OLE_EINPUT) */
int ole_record_load(ole_measured *md, const ole_model *m, double speed_kmh,
                    ole_record_data *rec, char *err, size_t errlen);
void ole_record_free(ole_record_data *rec);

typedef struct {
    int assessed;                  /* 0: no measured value (not assessed, not passed) */
    double measured, model, diff_pct, min, max;
    int pass;
} ole_criterion;

typedef struct {
    double corr, rms, shift_m;     /* after the best alignment (shift added to the record's x) */
    size_t n;                      /* samples compared */
    int done;
    double *curve;                 /* correlation at every shift tried: shift (-S + i) dx added, i = 0 .. 2S */
} ole_alignment;

typedef struct {
    ole_criterion cr[OLE_NCR];
    ole_force_stats meas_stats;    /* the record's force statistics over the window */
    ole_range_stats meas_height;   /* the record's filtered height over the window */
    ole_alignment force, height;
    double search_m, dx_m;
    long n_shift;                  /* shifts tried: 2 S + 1, S = floor(search_m / dx_m) */
    /* over the window on the model's samples: model and measured (filtered, at offset_m) */
    size_t n;
    double *x_m, *f_model, *f_meas, *h_model, *h_meas;   /* h_*: NULL without height */
    /* spectra of the unfiltered forces over the window (one-sided PSD, N^2/Hz) */
    size_t n_freq;
    double *freq_hz, *psd_model, *psd_meas;
} ole_comparison;

/* one-sided periodogram PSD (unit^2/Hz) of v, mean removed, Hann window, normalised so
 * that sum(out) * fs / n is the windowed mean square (out: n / 2 + 1 bins, bin k at k fs / n) */
int ole_psd_hann(const double *v, size_t n, double fs, double *out);
/* compare pantograph 0 of a post-processed run with the record */
int ole_compare_record(const ole_model *m, const ole_results *r, const ole_measured *md,
                       const ole_record_data *rec, ole_comparison *c, char *err, size_t errlen);
void ole_comparison_free(ole_comparison *c);
/* comparison.csv, spectrum.csv, passing.csv (span- and dropper-passing frequencies),
 * alignment.csv (correlation against shift), atomic */
int ole_write_comparison(const ole_model *m, double speed_kmh, const ole_comparison *c, const char *dir,
                         char *err, size_t errlen);
/* the keys of a case's measured: mapping, and the record's column names (NULL-terminated;
 * docs/model-file.md documents them, tests/test_docs.c checks it) */
extern const char *const ole_measured_keys[];
extern const char *const ole_measured_columns[];

#endif
