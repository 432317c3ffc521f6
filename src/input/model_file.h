/* model_file.h: the model-file reader's pieces shared with the route reader
 * (src/input/route_file.c): the description with the travel checked against a route's
 * length, and the key check of one mapping against a group of ole_model_file_keys. */
#ifndef OLE_MODEL_FILE_H
#define OLE_MODEL_FILE_H
#include "olesim.h"

/* ole_desc_from_yaml, with simulation.start_x_m, end_x_m, window_m (default [0, travel_m]) and
 * pantographs[].offset_m checked against travel_m instead of the catenary's length (travel_m <= 0:
 * the catenary's length, i.e. ole_desc_from_yaml) */
int ole_desc_from_yaml_travel(const ole_ynode *root, const char *path, double travel_m, ole_desc *d, char *err,
                              size_t errlen);
/* every key of mapping m (at dotted path `field`) is one of key group `group` (its parent, e.g.
 * "route.sections[]"): else OLE_EINPUT, "PATH:LINE: FIELD.KEY: unknown key (did you mean ...)" */
int ole_model_check_keys(const ole_ynode *m, const char *path, const char *field, const char *group, char *err,
                         size_t errlen);
#endif
