/* test_ynum.c: the number syntax (ynum.h) against PyYAML's own resolver expressions.
 *
 * ynum.c reads plain scalars with small functions of the text; here PyYAML's implicit
 * resolvers (yaml/resolver.py, YAML 1.1) and the forms the C side accepts are compiled as the
 * POSIX expressions they are, and both readings are compared on every short text over the
 * characters that matter and on variations of every form. */
#include <regex.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ynum.h"

enum { RX_BOOL, RX_FLOAT, RX_INT, RX_NULL, RX_TIME, RX_OK_INT, RX_OK_HEX, RX_OK_FLOAT, RX_OK_DOT, RX_OCTAL12, RX_N };
static const char *const PATTERNS[RX_N] = {
    "^(yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF)$",
    "^([-+]?[0-9][0-9_]*\\.[0-9_]*([eE][-+][0-9]+)?|\\.[0-9][0-9_]*([eE][-+][0-9]+)?"
    "|[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+\\.[0-9_]*|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN))$",
    "^([-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+"
    "|[-+]?[1-9][0-9_]*(:[0-5]?[0-9])+)$",
    "^(~|null|Null|NULL|)$",
    "^([0-9]{4}-[0-9]{2}-[0-9]{2}|[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}([Tt]|[ \t]+)[0-9]{1,2}:[0-9]{2}:[0-9]{2}"
    "(\\.[0-9]*)?([ \t]*(Z|[-+][0-9]{1,2}(:[0-9]{2})?))?)$",
    "^[-+]?(0|[1-9][0-9]*)$",
    "^[-+]?0x[0-9a-fA-F]+$",
    "^[-+]?[0-9]+\\.[0-9]*([eE][-+][0-9]+)?$",
    "^\\.[0-9]+([eE][-+][0-9]+)?$",
    "^[-+]?0o[0-7]+$",
};

typedef struct {
    regex_t rx[RX_N];
    long texts, differ;
} spec;

static int m(spec *sp, int which, const char *t) { return regexec(&sp->rx[which], t, 0, NULL, 0) == 0; }

static yn_kind spec_kind(spec *sp, const char *t)
{
    if (m(sp, RX_BOOL, t)) return YN_BOOL;
    if (m(sp, RX_FLOAT, t)) return YN_FLOAT;
    if (m(sp, RX_INT, t)) return YN_INT;
    if (!strcmp(t, "<<") || !strcmp(t, "=")) return YN_OTHER;
    if (m(sp, RX_NULL, t)) return YN_NULL;
    if (m(sp, RX_TIME, t)) return YN_OTHER;
    return YN_STR;
}

static void compare(spec *sp, const char *t)
{
    sp->texts++;
    yn_kind k = spec_kind(sp, t);
    int accepted = (k == YN_INT || k == YN_FLOAT) &&
                   (m(sp, RX_OK_INT, t) || m(sp, RX_OK_HEX, t) || m(sp, RX_OK_FLOAT, t) || m(sp, RX_OK_DOT, t));
    double v;
    char why[300];
    int rc = yn_number(t, &v, why, sizeof why);
    int b, is_bool = yn_bool(t, &b) == 0;
    int ok = yn_pyyaml_kind(t) == k && is_bool == m(sp, RX_BOOL, t);
    /* accepted forms are numbers unless too large; the YAML 1.2 octal form has its own hint */
    ok &= rc == 0 ? accepted : !accepted || strstr(why, "not a finite number") != NULL;
    ok &= (k == YN_STR && m(sp, RX_OCTAL12, t)) == (strstr(why, "YAML 1.2 octal") != NULL);
    if (!ok && sp->differ++ < 10) fprintf(stderr, "  ynum and PyYAML's expressions differ on '%s'\n", t);
}

static void all_texts(spec *sp, const char *alphabet, char *buf, int pos, int len)
{
    if (pos == len) {
        buf[len] = 0;
        compare(sp, buf);
        return;
    }
    for (const char *c = alphabet; *c; c++) {
        buf[pos] = *c;
        all_texts(sp, alphabet, buf, pos + 1, len);
    }
}

static void against_pyyaml(void)
{
    spec *sp = calloc(1, sizeof *sp);
    CHECK(sp != NULL);
    if (!sp) return;
    int compiled = 0;
    for (; compiled < RX_N; compiled++)
        if (regcomp(&sp->rx[compiled], PATTERNS[compiled], REG_EXTENDED | REG_NOSUB)) break;
    CHECK(compiled == RX_N);
    if (compiled == RX_N) {
        char buf[80];
        static const char *const ALPHABETS[] = { "015_:.eE+-xbo", "06:.T Zt-+\t", ".0inf+-aNxFb" };
        for (int a = 0; a < 3; a++)
            for (int len = 0; len <= 4; len++) all_texts(sp, ALPHABETS[a], buf, 0, len);
        /* every form, and each with one character replaced, inserted or removed */
        static const char *const FORMS[] = {
            "2001-12-14t21:59:43.10-05:00", "2001-12-14 21:59:43.10 -5", "2001-12-15T02:59:43.1Z", "2002-12-14",
            "2001-1-1\t\t1:00:00 Z", "190:20:30.15", "190:20:30", "-1_000.5e+10", ".5e-3", "0x_1F", "0b1_0",
            "-0o17", "+123.5", "1.0e+309", "0x1p3", "1:60", "1:5:59", "-.inf", ".NaN", "yes", "Off", "~", "<<",
            "017", "-0", "1.", "08", "=", "null" };
        static const char EDITS[] = "0159_:.eE+-xo TtZ\tfN";
        for (size_t f = 0; f < sizeof FORMS / sizeof *FORMS; f++) {
            const char *t = FORMS[f];
            size_t n = strlen(t);
            compare(sp, t);
            for (size_t i = 0; i <= n; i++)
                for (const char *c = EDITS; *c; c++) {
                    snprintf(buf, sizeof buf, "%.*s%c%s", (int)i, t, *c, i < n ? t + i + 1 : ""); /* replaced */
                    compare(sp, buf);
                    snprintf(buf, sizeof buf, "%.*s%c%s", (int)i, t, *c, t + i); /* inserted */
                    compare(sp, buf);
                }
            for (size_t i = 0; i < n; i++) { /* removed */
                snprintf(buf, sizeof buf, "%.*s%s", (int)i, t, t + i + 1);
                compare(sp, buf);
            }
        }
    }
    CHECK(sp->differ == 0);
    CHECK(sp->texts > 50000);
    for (int i = 0; i < compiled; i++) regfree(&sp->rx[i]);
    free(sp);
}

void tests_ynum(void)
{
    run_test("ynum: the same as PyYAML's expressions", against_pyyaml);
}
