/* test_snapio.c: a state's packing as runs of zeros and literals (snapio.h). */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "snapio.h"

/* Packed and unpacked, the bytes come back; the packed size is within its bound. */
static void roundtrip(const unsigned char *in, size_t n, size_t *packed)
{
    unsigned char *p = NULL, *u = NULL;
    size_t pn = 0, un = 0;
    CHECK(zeros_pack(in, n, &p, &pn) == 0);
    CHECK(pn <= n + 16);
    CHECK(zeros_unpack(p, pn, n, &u, &un) == 0);
    CHECK(un == n && (n == 0 || !memcmp(u, in, n)));
    if (packed) *packed = pn;
    free(p);
    free(u);
}

static void shapes(void)
{
    unsigned char b[4096] = { 0 };
    size_t pn;
    roundtrip(b, 0, &pn);
    CHECK(pn == 8 || pn == 16);
    memset(b, 0, sizeof b);
    roundtrip(b, sizeof b, &pn);
    CHECK(pn == 16); /* one record of zeros */
    for (size_t i = 0; i < sizeof b; i++) b[i] = (unsigned char)(1 + i % 251);
    roundtrip(b, sizeof b, &pn);
    CHECK(pn == sizeof b + 16); /* no zeros: one record of literals */
    /* short zero runs (1..7) stay literals; long ones are records; ends of every kind */
    memset(b, 0, sizeof b);
    for (size_t i = 0; i < sizeof b; i += 1 + i % 23) b[i] = (unsigned char)(i % 7 ? i : 1);
    roundtrip(b, sizeof b, NULL);
    const unsigned char ends[][3] = { { 1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 }, { 1, 0, 1 } };
    for (int k = 0; k < 4; k++) roundtrip(ends[k], 3, NULL);
    /* a mostly zero table, as the parameters are: packed to a small part */
    memset(b, 0, sizeof b);
    memcpy(b + 100, "weights", 7);
    memcpy(b + 3000, "feedback", 8);
    roundtrip(b, sizeof b, &pn);
    CHECK(pn < 100);
    /* random bytes, and random sparse bytes */
    srand(7);
    for (int t = 0; t < 50; t++) {
        size_t n = (size_t)(rand() % (int)sizeof b);
        for (size_t i = 0; i < n; i++) b[i] = t % 2 ? (unsigned char)rand() : (rand() % 9 ? 0 : (unsigned char)(1 + rand() % 255));
        roundtrip(b, n, NULL);
    }
}

/* Input that is not such records is refused, never read past its end. */
static void refused(void)
{
    unsigned char b[256], *p = NULL, *u = NULL;
    size_t pn = 0, un = 0;
    memset(b, 0, sizeof b);
    b[10] = 5;
    b[200] = 6;
    CHECK(zeros_pack(b, sizeof b, &p, &pn) == 0);
    CHECK(zeros_unpack(p, pn, sizeof b - 1, &u, &un) == -1); /* longer than allowed */
    for (size_t cut = 0; cut < pn; cut++) CHECK(zeros_unpack(p, cut, sizeof b, &u, &un) == -1);
    unsigned char *q = malloc(pn + 1);
    memcpy(q, p, pn);
    q[pn] = 0;
    CHECK(zeros_unpack(q, pn + 1, sizeof b, &u, &un) == -1); /* a byte left over */
    memcpy(q, p, pn);
    q[8] ^= 0x40; /* the first record's zeros past the whole length */
    CHECK(zeros_unpack(q, pn, sizeof b, &u, &un) == -1);
    memcpy(q, p, pn);
    q[0] ^= 1; /* the whole length not what the records make */
    CHECK(zeros_unpack(q, pn, sizeof b, &u, &un) == -1);
    memcpy(q, p, pn);
    q[12] = 0xff; /* literals past the input's end */
    CHECK(zeros_unpack(q, pn, sizeof b, &u, &un) == -1);
    free(q);
    free(p);
}

void tests_snapio(void)
{
    run_test("snapio: zero runs packed and unpacked", shapes);
    run_test("snapio: malformed packing refused", refused);
}
