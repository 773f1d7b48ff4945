/* helpers.h: loading parameters in the C unit tests. */
#ifndef TAGA_TEST_HELPERS_H
#define TAGA_TEST_HELPERS_H
#include "params.h"

/* Load files (NULL-terminated) plus sets; returns 0 or -1 with err. p and reg are filled. */
int load_params(const char *const *files, const char *const *sets, tg_params *p, tg_registry *reg,
                yt_error *err);
/* One model file plus sets, checked to load (a failed CHECK otherwise); free() the result. */
tg_params *load_model(const char *file, const char *const *sets);
/* Write text to a temporary file and return its path (static buffer). */
const char *temp_yaml(const char *name, const char *text);

#endif
