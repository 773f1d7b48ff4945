/* eig.c: eigenvalues of a small dense nonsymmetric matrix: balancing, reduction to Hessenberg
 * form and the Francis double-shift QR iteration (see include/eig.h). Indices below are
 * 1-based, as in EISPACK and Numerical Recipes, through the macro A(i, j). */
#include "eig.h"

#include <math.h>
#include <stdlib.h>

#define A(i, j) a[((i) - 1) * n + ((j) - 1)]
#define MAX_ITS 60

static double sign_of(double a, double b) { return b >= 0 ? fabs(a) : -fabs(a); }

/* Scale rows and columns by powers of 2 until each row's and column's off-diagonal norms are
 * within a factor 2 of each other (a similarity: the eigenvalues do not change). */
static void balance(int n, double *a)
{
    const double radix = 2.0, sqrdx = radix * radix;
    for (int done = 0, pass = 0; !done && pass < 1000; pass++) {
        done = 1;
        for (int i = 1; i <= n; i++) {
            double r = 0, c = 0;
            for (int j = 1; j <= n; j++)
                if (j != i) {
                    c += fabs(A(j, i));
                    r += fabs(A(i, j));
                }
            if (c == 0 || r == 0) continue;
            double g = r / radix, f = 1, s = c + r;
            while (c < g) { f *= radix; c *= sqrdx; }
            g = r * radix;
            while (c > g) { f /= radix; c /= sqrdx; }
            if ((c + r) / f < 0.95 * s) {
                done = 0;
                g = 1 / f;
                for (int j = 1; j <= n; j++) A(i, j) *= g;
                for (int j = 1; j <= n; j++) A(j, i) *= f;
            }
        }
    }
}

/* Upper Hessenberg form by elimination with partial pivoting; below the subdiagonal set to 0. */
static void hessenberg(int n, double *a)
{
    for (int m = 2; m < n; m++) {
        double x = 0;
        int i = m;
        for (int j = m; j <= n; j++)
            if (fabs(A(j, m - 1)) > fabs(x)) {
                x = A(j, m - 1);
                i = j;
            }
        if (i != m) {
            for (int j = m - 1; j <= n; j++) { double t = A(i, j); A(i, j) = A(m, j); A(m, j) = t; }
            for (int j = 1; j <= n; j++) { double t = A(j, i); A(j, i) = A(j, m); A(j, m) = t; }
        }
        if (x != 0)
            for (i = m + 1; i <= n; i++) {
                double y = A(i, m - 1);
                if (y == 0) continue;
                y /= x;
                A(i, m - 1) = y;
                for (int j = m; j <= n; j++) A(i, j) -= y * A(m, j);
                for (int j = 1; j <= n; j++) A(j, m) += y * A(j, i);
            }
    }
    for (int i = 3; i <= n; i++)
        for (int j = 1; j <= i - 2; j++) A(i, j) = 0;
}

/* Eigenvalues of an upper Hessenberg matrix (destroyed), wr/wi 1-based through w - 1. */
static int hqr(int n, double *a, double *wr, double *wi)
{
    double anorm = 0;
    for (int i = 1; i <= n; i++)
        for (int j = i > 1 ? i - 1 : 1; j <= n; j++) anorm += fabs(A(i, j));
    int nn = n, l = 1;
    double t = 0, p = 0, q = 0, r = 0, s, w, x, y, z;
    while (nn >= 1) {
        int its = 0;
        do {
            for (l = nn; l >= 2; l--) {
                s = fabs(A(l - 1, l - 1)) + fabs(A(l, l));
                if (s == 0) s = anorm;
                if (fabs(A(l, l - 1)) + s == s) {
                    A(l, l - 1) = 0;
                    break;
                }
            }
            x = A(nn, nn);
            if (l == nn) { /* one root found */
                wr[nn - 1] = x + t;
                wi[nn - 1] = 0;
                nn--;
            } else {
                y = A(nn - 1, nn - 1);
                w = A(nn, nn - 1) * A(nn - 1, nn);
                if (l == nn - 1) { /* two roots found */
                    p = 0.5 * (y - x);
                    q = p * p + w;
                    z = sqrt(fabs(q));
                    x += t;
                    if (q >= 0) { /* a real pair */
                        z = p + sign_of(z, p);
                        wr[nn - 2] = wr[nn - 1] = x + z;
                        if (z != 0) wr[nn - 1] = x - w / z;
                        wi[nn - 2] = wi[nn - 1] = 0;
                    } else { /* a complex pair */
                        wr[nn - 2] = wr[nn - 1] = x + p;
                        wi[nn - 2] = z;
                        wi[nn - 1] = -z;
                    }
                    nn -= 2;
                } else { /* no roots found yet: iterate */
                    if (its == MAX_ITS) return -1;
                    if (its && its % 10 == 0) { /* an exceptional shift */
                        t += x;
                        for (int i = 1; i <= nn; i++) A(i, i) -= x;
                        s = fabs(A(nn, nn - 1)) + fabs(A(nn - 1, nn - 2));
                        y = x = 0.75 * s;
                        w = -0.4375 * s * s;
                    }
                    ++its;
                    int m;
                    for (m = nn - 2; m >= l; m--) { /* two consecutive small subdiagonal elements */
                        z = A(m, m);
                        r = x - z;
                        s = y - z;
                        p = (r * s - w) / A(m + 1, m) + A(m, m + 1);
                        q = A(m + 1, m + 1) - z - r - s;
                        r = A(m + 2, m + 1);
                        s = fabs(p) + fabs(q) + fabs(r);
                        p /= s;
                        q /= s;
                        r /= s;
                        if (m == l) break;
                        double u = fabs(A(m, m - 1)) * (fabs(q) + fabs(r));
                        double v = fabs(p) * (fabs(A(m - 1, m - 1)) + fabs(z) + fabs(A(m + 1, m + 1)));
                        if (u + v == v) break;
                    }
                    for (int i = m + 2; i <= nn; i++) {
                        A(i, i - 2) = 0;
                        if (i != m + 2) A(i, i - 3) = 0;
                    }
                    for (int k = m; k <= nn - 1; k++) { /* a double QR step on rows l..nn, columns m..nn */
                        if (k != m) {
                            p = A(k, k - 1);
                            q = A(k + 1, k - 1);
                            r = 0;
                            if (k != nn - 1) r = A(k + 2, k - 1);
                            if ((x = fabs(p) + fabs(q) + fabs(r)) != 0) {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        if ((s = sign_of(sqrt(p * p + q * q + r * r), p)) != 0) {
                            if (k == m) {
                                if (l != m) A(k, k - 1) = -A(k, k - 1);
                            } else A(k, k - 1) = -s * x;
                            p += s;
                            x = p / s;
                            y = q / s;
                            z = r / s;
                            q /= p;
                            r /= p;
                            for (int j = k; j <= nn; j++) {
                                p = A(k, j) + q * A(k + 1, j);
                                if (k != nn - 1) {
                                    p += r * A(k + 2, j);
                                    A(k + 2, j) -= p * z;
                                }
                                A(k + 1, j) -= p * y;
                                A(k, j) -= p * x;
                            }
                            int mmin = nn < k + 3 ? nn : k + 3;
                            for (int i = l; i <= mmin; i++) {
                                p = x * A(i, k) + y * A(i, k + 1);
                                if (k != nn - 1) {
                                    p += z * A(i, k + 2);
                                    A(i, k + 2) -= p * r;
                                }
                                A(i, k + 1) -= p * q;
                                A(i, k) -= p;
                            }
                        }
                    }
                }
            }
        } while (nn >= 1 && l < nn - 1);
    }
    return 0;
}

int eig_nonsym(int n, double *a, double *wr, double *wi)
{
    if (n < 1) return -1;
    for (int i = 0; i < n * n; i++)
        if (!isfinite(a[i])) return -1;
    balance(n, a);
    hessenberg(n, a);
    if (hqr(n, a, wr, wi)) return -1;
    for (int i = 0; i < n; i++)
        if (!isfinite(wr[i]) || !isfinite(wi[i])) return -1;
    return 0;
}

static int before(double ar, double ai, double br, double bi)
{
    double ma = hypot(ar, ai), mb = hypot(br, bi);
    if (ma != mb) return ma > mb;
    if (ar != br) return ar > br;
    return ai > bi;
}

void eig_sort(int n, double *wr, double *wi)
{
    for (int i = 1; i < n; i++) /* insertion sort: n is small */
        for (int j = i; j > 0 && before(wr[j], wi[j], wr[j - 1], wi[j - 1]); j--) {
            double t = wr[j]; wr[j] = wr[j - 1]; wr[j - 1] = t;
            t = wi[j]; wi[j] = wi[j - 1]; wi[j - 1] = t;
        }
}
