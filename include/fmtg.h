/* fmtg.h: printf's "%.9g" of a double, faster (fmtg.c). */
#ifndef TAGA_FMTG_H
#define TAGA_FMTG_H

#define FMT_G9_MAX 32 /* room for any "%.9g" text and its terminating zero */

/* Writes snprintf(out, FMT_G9_MAX, "%.9g", v)'s text, byte for byte, and returns its length. */
int fmt_g9(char *out, double v);

#endif
