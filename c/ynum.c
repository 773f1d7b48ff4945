/* ynum.c: plain YAML scalars read as PyYAML reads them (see include/ynum.h). */
#include "ynum.h"

#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* PyYAML's implicit resolvers (yaml/resolver.py, YAML 1.1) and the forms the C side accepts,
 * each a function of the text alone. A scalar matches a form only as a whole; each form's
 * regular expression, as PyYAML writes it, is given above its function. Every piece of a form
 * that is a run of characters is followed by a character that cannot continue the run (or by
 * the end), so the longest run is the only one that can match and no backtracking is needed. */

static const char DIGITS[] = "0123456789";
static const char DIGITS_[] = "0123456789_";

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* The characters at p past one optional sign. */
static const char *past_sign(const char *p) { return p + (*p == '-' || *p == '+'); }

/* A run of lo to hi characters of set at p, and nothing of set after it: its end, or NULL. */
static const char *run(const char *p, const char *set, size_t lo, size_t hi)
{
    size_t n = strspn(p, set);
    return n >= lo && n <= hi ? p + n : NULL;
}

/* ([eE][-+][0-9]+)?$ at p */
static int exponent_then_end(const char *p)
{
    if (!*p) return 1;
    if ((p[0] != 'e' && p[0] != 'E') || (p[1] != '-' && p[1] != '+')) return 0;
    const char *q = run(p + 2, DIGITS, 1, (size_t)-1);
    return q && !*q;
}

/* (:[0-5]?[0-9])+ at p, the base-60 digits: their end, or NULL. What follows them (a dot or
 * the end) is no digit, so each group is a colon and one digit, or two with the first 0-5. */
static const char *base60_groups(const char *p)
{
    const char *q = p;
    while (*q == ':') {
        const char *e = run(q + 1, DIGITS, 1, 2);
        if (!e || (e - q == 3 && q[1] > '5')) return NULL;
        q = e;
    }
    return q == p ? NULL : q;
}

/* ^(yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF)$ */
static int is_bool(const char *t)
{
    static const char *const WORDS[] = { "yes", "Yes", "YES", "no", "No", "NO", "true", "True", "TRUE",
                                         "false", "False", "FALSE", "on", "On", "ON", "off", "Off", "OFF" };
    for (size_t i = 0; i < sizeof WORDS / sizeof *WORDS; i++)
        if (!strcmp(t, WORDS[i])) return 1;
    return 0;
}

/* ^([-+]?[0-9][0-9_]*\.[0-9_]*([eE][-+][0-9]+)?|\.[0-9][0-9_]*([eE][-+][0-9]+)?
 *  |[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+\.[0-9_]*|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))$ */
static int is_pyyaml_float(const char *t)
{
    const char *p = past_sign(t);
    if (is_digit(*p)) {
        p += strspn(p, DIGITS_);
        if (*p == '.') return exponent_then_end(p + 1 + strspn(p + 1, DIGITS_));
        p = *p == ':' ? base60_groups(p) : NULL;
        return p && *p == '.' && !p[1 + strspn(p + 1, DIGITS_)];
    }
    if (*p != '.') return 0;
    if (!strcmp(p + 1, "inf") || !strcmp(p + 1, "Inf") || !strcmp(p + 1, "INF")) return 1;
    if (p != t) return 0; /* the forms below take no sign */
    if (!strcmp(p + 1, "nan") || !strcmp(p + 1, "NaN") || !strcmp(p + 1, "NAN")) return 1;
    return is_digit(p[1]) && exponent_then_end(p + 1 + strspn(p + 1, DIGITS_));
}

/* ^([-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+
 *  |[-+]?[1-9][0-9_]*(:[0-5]?[0-9])+)$ */
static int is_pyyaml_int(const char *t)
{
    const char *p = past_sign(t), *q;
    if (p[0] == '0' && p[1] == 'b') return (q = run(p + 2, "01_", 1, (size_t)-1)) && !*q;
    if (p[0] == '0' && p[1] == 'x') return (q = run(p + 2, "0123456789abcdefABCDEF_", 1, (size_t)-1)) && !*q;
    if (p[0] == '0') return !p[1] || ((q = run(p + 1, "01234567_", 1, (size_t)-1)) && !*q);
    if (p[0] < '1' || p[0] > '9') return 0;
    p += strspn(p, DIGITS_);
    if (!*p) return 1;
    return *p == ':' && (q = base60_groups(p)) && !*q;
}

/* ^(~|null|Null|NULL|)$ */
static int is_null(const char *t)
{
    return !*t || !strcmp(t, "~") || !strcmp(t, "null") || !strcmp(t, "Null") || !strcmp(t, "NULL");
}

/* ^([0-9]{4}-[0-9]{2}-[0-9]{2}|[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}([Tt]|[ \t]+)[0-9]{1,2}:[0-9]{2}:[0-9]{2}
 *  (\.[0-9]*)?([ \t]*(Z|[-+][0-9]{1,2}(:[0-9]{2})?))?)$ */
static int is_timestamp(const char *t)
{
    const char *p = run(t, DIGITS, 4, 4), *q;
    if (!p || *p != '-') return 0;
    const char *m = run(p + 1, DIGITS, 1, 2), *d;
    if (!m || *m != '-' || !(d = run(m + 1, DIGITS, 1, 2))) return 0;
    if (!*d) return m - p == 3 && d - m == 3; /* a date alone: two digits each */
    if (*d == 'T' || *d == 't') d++;
    else if ((q = d + strspn(d, " \t")) != d) d = q;
    else return 0;
    if (!(d = run(d, DIGITS, 1, 2)) || *d != ':' || !(d = run(d + 1, DIGITS, 2, 2)) || *d != ':' ||
        !(d = run(d + 1, DIGITS, 2, 2)))
        return 0;
    if (*d == '.') d += 1 + strspn(d + 1, DIGITS);
    if (!*d) return 1;
    d += strspn(d, " \t");
    if (*d == 'Z') return !d[1];
    if (*d != '-' && *d != '+') return 0;
    if (!(d = run(d + 1, DIGITS, 1, 2))) return 0;
    if (!*d) return 1;
    return *d == ':' && (d = run(d + 1, DIGITS, 2, 2)) && !*d;
}

/* The forms the C side reads as numbers: ^[-+]?(0|[1-9][0-9]*)$, ^[-+]?0x[0-9a-fA-F]+$,
 * ^[-+]?[0-9]+\.[0-9]*([eE][-+][0-9]+)?$ and ^\.[0-9]+([eE][-+][0-9]+)?$ */
static int is_accepted_number(const char *t)
{
    const char *p = past_sign(t), *q;
    if (p[0] == '0' && !p[1]) return 1;
    if (p[0] >= '1' && p[0] <= '9' && !p[strspn(p, DIGITS)]) return 1;
    if (p[0] == '0' && p[1] == 'x') return (q = run(p + 2, "0123456789abcdefABCDEF", 1, (size_t)-1)) && !*q;
    if (is_digit(p[0])) {
        p += strspn(p, DIGITS);
        return *p == '.' && exponent_then_end(p + 1 + strspn(p + 1, DIGITS));
    }
    return t[0] == '.' && is_digit(t[1]) && exponent_then_end(t + 1 + strspn(t + 1, DIGITS));
}

/* ^[-+]?0o[0-7]+$, YAML 1.2's octal, which PyYAML reads as text */
static int is_octal12(const char *t)
{
    const char *p = past_sign(t), *q;
    return p[0] == '0' && p[1] == 'o' && (q = run(p + 2, "01234567", 1, (size_t)-1)) && !*q;
}

yn_kind yn_pyyaml_kind(const char *t)
{
    /* PyYAML tries its resolvers in this order (bool, float, int, merge, null, timestamp, value) */
    if (is_bool(t)) return YN_BOOL;
    if (is_pyyaml_float(t)) return YN_FLOAT;
    if (is_pyyaml_int(t)) return YN_INT;
    if (!strcmp(t, "<<") || !strcmp(t, "=")) return YN_OTHER;
    if (is_null(t)) return YN_NULL;
    if (is_timestamp(t)) return YN_OTHER;
    return YN_STR;
}

const char *yn_kind_name(yn_kind k)
{
    switch (k) {
    case YN_STR: return "text";
    case YN_NULL: return "null";
    case YN_BOOL: return "a boolean";
    case YN_INT: return "an integer";
    case YN_FLOAT: return "a decimal number";
    default: return "a date, a merge key or a value key";
    }
}

/* The shortest decimal that reads back as v, in a form both readers take as that number. */
static void suggest(double v, char *out, size_t n)
{
    char buf[64];
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) break;
    }
    char *e = strchr(buf, 'e');
    if (e && !strchr(buf, '.')) snprintf(out, n, "%.*s.0%s", (int)(e - buf), buf, e);
    else snprintf(out, n, "%s", buf);
}

static int full_strtod(const char *t, double *v)
{
    char *end;
    if (!*t) return 0;
    *v = strtod(t, &end);
    return *end == 0 && end != t;
}

int yn_number(const char *t, double *out, char *why, size_t n)
{
    char tmp[8];
    if (!why) { why = tmp; n = sizeof tmp; }
    why[0] = 0;
    yn_kind k = yn_pyyaml_kind(t);
    double v;
    if (k == YN_INT || k == YN_FLOAT) {
        if (is_accepted_number(t)) {
            if (!full_strtod(t, &v)) return -1;
            if (!isfinite(v)) {
                snprintf(why, n, "too large: not a finite number");
                return -1;
            }
            *out = v;
            return 0;
        }
        if (strchr(t, '_'))
            snprintf(why, n, "PyYAML (YAML 1.1) reads it as a number with the '_' left out; write it without '_'");
        else if (strchr(t, ':'))
            snprintf(why, n, "PyYAML (YAML 1.1) reads it as a sexagesimal (base 60) number; write it in decimal");
        else if (strstr(t, "inf") || strstr(t, "Inf") || strstr(t, "INF") || strstr(t, "nan") ||
                 strstr(t, "NaN") || strstr(t, "NAN"))
            snprintf(why, n, "not a finite number");
        else if (strchr(t, 'b'))
            snprintf(why, n, "PyYAML (YAML 1.1) reads it as a binary number; write it in decimal");
        else {
            const char *d = t + (*t == '-' || *t == '+');
            long oct = strtol(d, NULL, 8);
            snprintf(why, n, "PyYAML (YAML 1.1) reads a number with a leading zero as octal (%s%ld), C would "
                     "read it as decimal; write it without the leading zero", *t == '-' ? "-" : "", oct);
        }
        return -1;
    }
    if (k == YN_STR) {
        if (is_octal12(t)) {
            snprintf(why, n, "PyYAML (YAML 1.1) reads the YAML 1.2 octal form as text; write it in decimal");
        } else if (full_strtod(t, &v)) {
            const char *d = t + (*t == '-' || *t == '+');
            char s[64];
            suggest(v, s, sizeof s);
            if (!isfinite(v)) snprintf(why, n, "not a finite number");
            else if (d[0] == '0' && d[1] >= '0' && d[1] <= '9' && !strpbrk(d, ".eE"))
                snprintf(why, n, "PyYAML (YAML 1.1) reads a number with a leading zero as octal or as text; "
                         "write %s", s);
            else {
                snprintf(why, n, "PyYAML (YAML 1.1) reads it as text, not as a number (an exponent needs a "
                         "dot and a sign, a leading dot no sign; no hexadecimal fractions); write %s", s);
            }
        }
        return -1;
    }
    return -1;
}

int yn_bool(const char *t, int *out)
{
    if (!is_bool(t)) return -1;
    *out = t[0] == 'y' || t[0] == 'Y' || t[0] == 't' || t[0] == 'T' || !strcmp(t, "on") || !strcmp(t, "On") ||
           !strcmp(t, "ON");
    return 0;
}

/* ---- taga resolve --numbers ------------------------------------------------------------- */

static void collect(json_t *out, const ynode *n, const char *path)
{
    char sub[1024];
    if (n->kind == YT_SCALAR) {
        double v;
        int b;
        if (n->quoted) return;
        if (yn_number(n->text, &v, NULL, 0) == 0) json_object_set_new(out, path, json_real(v));
        else if (yn_bool(n->text, &b) == 0) json_object_set_new(out, path, json_boolean(b));
        return;
    }
    for (size_t i = 0; i < n->n; i++) {
        if (n->kind == YT_MAP) snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", n->keys[i]);
        else snprintf(sub, sizeof sub, "%s%s%zu", path, *path ? "." : "", i);
        collect(out, n->items[i], sub);
    }
}

int yn_dump_numbers(FILE *f, const ynode *root)
{
    json_t *out = json_object();
    collect(out, root, "");
    int rc = json_dumpf(out, f, JSON_INDENT(1) | JSON_REAL_PRECISION(17) | JSON_SORT_KEYS);
    fputc('\n', f);
    json_decref(out);
    return rc ? -1 : 0;
}
