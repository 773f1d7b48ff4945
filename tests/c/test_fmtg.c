/* test_fmtg.c: fmt_g9 writes snprintf's "%.9g" byte for byte (the trace's every value). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fmtg.h"

static uint64_t rng = 0x9e3779b97f4a7c15ULL;

static uint64_t next(void) /* xorshift64* */
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 2685821657736338717ULL;
}

static int mismatches = 0;

static void same(double v)
{
    char a[FMT_G9_MAX], b[64];
    int n = fmt_g9(a, v);
    snprintf(b, sizeof b, "%.9g", v);
    if (strcmp(a, b) || n != (int)strlen(b)) {
        if (mismatches++ < 10) fprintf(stderr, "fmt_g9(%a) = \"%s\", printf \"%s\"\n", v, a, b);
    }
}

static void test_special(void)
{
    double v[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 0.1, 1e-5, 1e-4, 9.9999999995e-5, 0.0001, 123456789.0, 1234567890.0,
                   999999999.0, 999999999.5, 999999998.5, 9999999995.0, 1e9, 1e-19, 1e-20, 1e27, 1e28, 1e300, 5e-324,
                   2.2250738585072014e-308, 1.7976931348623157e308, 0.000123456789, 12.5, 0.125, 1.00000000049999,
                   1.0000000005, 1.0000000015, 3.14159265358979, -2.71828182845905, 100.0, 1e8, 99999999.95,
                   INFINITY, -INFINITY, NAN };
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) same(v[i]);
    for (int e = -30; e <= 30; e++) { /* every power of ten, and its three neighbours each side */
        double lo = pow(10.0, e), hi = lo;
        same(lo);
        for (int k = 0; k < 3; k++) {
            same(lo = nextafter(lo, 0.0));
            same(hi = nextafter(hi, INFINITY));
        }
    }
    for (int i = 0; i <= 2000; i++) same(i / 8.0); /* exact halves and eighths, ties of the ninth digit */
    for (long i = 0; i <= 200000; i++) same(1e8 + i + 0.5); /* ties at the ninth digit: half to even */
    CHECK(mismatches == 0);
}

static void test_random(void)
{
    /* 3,000,000 values of each kind (4 s of CPU); `make test-fast` sets TAGA_UNITS_FAST=1 for a
       sixth of them, the same sequence's start (make test runs them all) */
    const char *fast = getenv("TAGA_UNITS_FAST");
    const int n = fast && strcmp(fast, "1") == 0 ? 500000 : 3000000;
    for (int i = 0; i < n; i++) { /* any bit pattern: every exponent, NaNs, subnormals */
        uint64_t u = next();
        double v;
        memcpy(&v, &u, sizeof v);
        same(v);
    }
    for (int i = 0; i < n; i++) { /* the trace's values: +-1e-12 to 1e6, uniform in log */
        double m = (double)(next() >> 11) / 9007199254740992.0;
        double v = pow(10.0, -12.0 + 18.0 * m) * ((next() & 1) ? 1.0 : -1.0);
        same(v);
    }
    CHECK(mismatches == 0);
}

void tests_fmtg(void)
{
    run_test("fmt_g9 special values", test_special);
    run_test("fmt_g9 random values", test_random);
}
