/* eig.h: the eigenvalues of a small dense real matrix, symmetric or not (eig.c), free of ODE.
 *
 * The matrix is balanced (rows and columns scaled by powers of two so that their norms match,
 * which leaves the eigenvalues as they are and makes them better conditioned), reduced to upper
 * Hessenberg form by Gaussian elimination with pivoting (stabilised elementary similarity
 * transformations), and its eigenvalues found by the Francis double-shift QR iteration
 * (EISPACK's balanc, elmhes and hqr, as in Numerical Recipes 11.5-11.6). A complex pair comes
 * out as two consecutive entries, the one with the positive imaginary part first.
 */
#ifndef TAGA_EIG_H
#define TAGA_EIG_H

/* The n eigenvalues of the n x n matrix a (row-major: a[i * n + j]; overwritten) into wr (real
 * parts) and wi (imaginary parts), in no particular order. Returns 0, or -1 when n < 1, an
 * entry is not finite, or the iteration did not converge (60 iterations for one eigenvalue). */
int eig_nonsym(int n, double *a, double *wr, double *wi);

/* Sort eigenvalues by decreasing modulus (a complex pair stays together, positive imaginary
 * part first; ties by decreasing real part). */
void eig_sort(int n, double *wr, double *wi);

#endif
