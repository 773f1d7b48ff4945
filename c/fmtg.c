/* fmtg.c: "%.9g" without printf's general machinery: the trace's every value (output.c).
 *
 * The nine significant digits are the value times an exact power of ten in long double (x87's
 * 64-bit mantissa: 10^k is exact up to k = 27), rounded to an integer: one rounding of relative
 * error <= 2^-64, so that the integer is printf's (exact decimal, round half to even) unless the
 * scaled value lies within 1e-6 of a half; those, and values outside 1e-19 to 1e27 whose
 * power is not exact, NaN and infinity, go to snprintf. The text then follows %g: fixed
 * notation when the decimal exponent X is -4 <= X < 9, else d.ddddddddde+XX, trailing zeros
 * and a bare point removed. tests/c/test_fmtg.c compares it with snprintf on many values.
 */
#include "fmtg.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#if LDBL_MANT_DIG >= 64
#define FMTG_FAST 1
#else
#define FMTG_FAST 0
#endif

static int slow(char *out, double v)
{
    return snprintf(out, FMT_G9_MAX, "%.9g", v);
}

#if FMTG_FAST
static const long double POW10[28] = { /* 10^k, exact in long double */
    1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L, 1e7L, 1e8L, 1e9L, 1e10L, 1e11L, 1e12L, 1e13L,
    1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L,
};

/* |v| = n x 10^(e - 8) with 10^8 <= n < 10^9, rounded as printf rounds; 0 when unsure. */
static int digits9(double a, unsigned long *n, int *e)
{
    int x = (int)floor(log10(a));
    for (int tries = 0; tries < 2; tries++) {
        int k = 8 - x;
        if (k > 27 || k < -27) return 0;
        long double s = k >= 0 ? (long double)a * POW10[k] : (long double)a / POW10[-k];
        if (s < 1e8L) { x--; continue; }
        if (s >= 1e9L) { x++; continue; }
        long double fl = floorl(s), fr = s - fl;
        if (fabsl(fr - 0.5L) < 1e-6L) return 0; /* near a half: printf's exact rounding decides */
        unsigned long m = (unsigned long)fl + (fr > 0.5L);
        if (m == 1000000000UL) {
            m = 100000000UL;
            x++;
        }
        *n = m;
        *e = x;
        return 1;
    }
    return 0;
}
#endif

int fmt_g9(char *out, double v)
{
#if FMTG_FAST
    if (!isfinite(v)) return slow(out, v);
    char *p = out;
    if (signbit(v)) *p++ = '-';
    double a = fabs(v);
    if (a == 0.0) {
        *p++ = '0';
        *p = 0;
        return (int)(p - out);
    }
    unsigned long n;
    int x;
    if (!digits9(a, &n, &x)) return slow(out, v);
    char d[9];
    for (int i = 8; i >= 0; i--) {
        d[i] = (char)('0' + n % 10);
        n /= 10;
    }
    int nd = 9;
    while (nd > 1 && d[nd - 1] == '0') nd--; /* %g drops trailing zeros */
    if (x >= -4 && x < 9) {
        if (x >= 0) {
            for (int i = 0; i <= x; i++) *p++ = i < nd ? d[i] : '0';
            if (nd > x + 1) {
                *p++ = '.';
                for (int i = x + 1; i < nd; i++) *p++ = d[i];
            }
        } else {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -x - 1; i++) *p++ = '0';
            for (int i = 0; i < nd; i++) *p++ = d[i];
        }
    } else {
        *p++ = d[0];
        if (nd > 1) {
            *p++ = '.';
            for (int i = 1; i < nd; i++) *p++ = d[i];
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        int ax = x < 0 ? -x : x;
        if (ax >= 100) *p++ = (char)('0' + ax / 100);
        *p++ = (char)('0' + ax / 10 % 10);
        *p++ = (char)('0' + ax % 10);
    }
    *p = 0;
    return (int)(p - out);
#else
    return slow(out, v);
#endif
}
