/* ynum.c: plain YAML scalars read as PyYAML reads them (see include/ynum.h). */
#include "ynum.h"

#include <jansson.h>
#include <math.h>
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* PyYAML's implicit resolvers (yaml/resolver.py, YAML 1.1), as POSIX extended expressions,
 * then the forms the C side accepts. Compiled once: a constant table, not run state. */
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
static regex_t RX[RX_N];
static int rx_ready;

static int match(int which, const char *text)
{
    if (!rx_ready) {
        for (int i = 0; i < RX_N; i++)
            if (regcomp(&RX[i], PATTERNS[i], REG_EXTENDED | REG_NOSUB)) {
                fprintf(stderr, "taga: internal error: bad pattern %d\n", i);
                exit(3);
            }
        rx_ready = 1;
    }
    return regexec(&RX[which], text, 0, NULL, 0) == 0;
}

yn_kind yn_pyyaml_kind(const char *t)
{
    /* PyYAML tries its resolvers in this order (bool, float, int, merge, null, timestamp, value) */
    if (match(RX_BOOL, t)) return YN_BOOL;
    if (match(RX_FLOAT, t)) return YN_FLOAT;
    if (match(RX_INT, t)) return YN_INT;
    if (!strcmp(t, "<<") || !strcmp(t, "=")) return YN_OTHER;
    if (match(RX_NULL, t)) return YN_NULL;
    if (match(RX_TIME, t)) return YN_OTHER;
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
        if (match(RX_OK_INT, t) || match(RX_OK_HEX, t) || match(RX_OK_FLOAT, t) || match(RX_OK_DOT, t)) {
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
        if (match(RX_OCTAL12, t)) {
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
    if (!match(RX_BOOL, t)) return -1;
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
