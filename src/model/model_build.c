/* model_build.c: a description made into the model every run uses: checked against the
 * machine's memory before it is built, compiled (model.c), and refused when a dropper would
 * need compression to hold the designed contact-wire profile (static.c finds them: droppers
 * take tension only, so the designed profile cannot be held).  The command line and the
 * handle API (src/api/) both build their models here. */
#include <stdio.h>
#include "olesim.h"

int ole_model_build(const ole_desc *d, ole_model **m, char *err, size_t errlen)
{
    *m = NULL;
    int rc = ole_check_memory(d, 0.0, err, errlen);   /* the model alone: before building it */
    if (!rc) rc = ole_model_compile(d, m, err, errlen);
    if (rc || !(*m)->warn_compression) return rc;
    const ole_dropper *dr = &(*m)->droppers[(*m)->compression_dropper];
    snprintf(err, errlen, "static equilibrium: dropper %d of span %d (x = %.3f m) would need a compression "
             "of %.1f N to hold the designed profile (%d dropper(s) in all); droppers take tension only: "
             "check the pre-sag (presag_mm / presag_ratio), the masses and the heights",
             dr->k + 1, dr->span + 1, dr->x_m, (*m)->compression_N, (*m)->warn_compression);
    ole_model_free(*m);
    *m = NULL;
    return OLE_ENUM;
}
