/* ynum: one reading of plain YAML scalars for the C and the Python side.
 *
 * The Python side reads parameter files with PyYAML, which resolves plain scalars by YAML 1.1
 * (`017` is the octal 15, `1e5` without a dot is text, `1_000` is 1000, `yes` is true); libyaml
 * resolves nothing. The C side therefore accepts as a number only the forms that PyYAML reads
 * as the same number, and refuses (with a hint) every scalar the two would read differently:
 *
 *   accepted:  [-+]?(0|[1-9][0-9]*)            integers           5, -0, +5
 *              [-+]?0x[0-9a-fA-F]+             hexadecimal        0x11 (17)
 *              [-+]?[0-9]+.[0-9]*([eE][-+][0-9]+)?   decimals     1.0, 1., 1.0e+5, 1.5e-3
 *              .[0-9]+([eE][-+][0-9]+)?        decimals           .5
 *   refused:   017 (octal for PyYAML), 0o17, 0b101, 1_000, 1:30 (sexagesimal), 1e5 and 1.0e5
 *              (text for PyYAML: an exponent needs a dot and a sign), -.5, 0x1p3, inf, nan,
 *              .inf, .nan (not finite), quoted or !!str values (text).
 *
 * Booleans are what PyYAML reads as booleans: true/false, yes/no, on/off in lower case, with a
 * capital or in capitals. Null is ~, null, Null, NULL or nothing.
 */
#ifndef TAGA_YNUM_H
#define TAGA_YNUM_H

#include <stddef.h>
#include <stdio.h>

#include "ytree.h"

typedef enum { YN_STR, YN_NULL, YN_BOOL, YN_INT, YN_FLOAT, YN_OTHER } yn_kind;

/* How PyYAML's SafeLoader resolves a plain scalar (YN_OTHER: merge `<<` or value `=`). */
yn_kind yn_pyyaml_kind(const char *text);
const char *yn_kind_name(yn_kind k);

/* A plain scalar as a finite number both readers agree on: 0 and *out. Otherwise -1 and, in
 * why (may be NULL), the reason and what to write instead (empty when it is no number at all). */
int yn_number(const char *text, double *out, char *why, size_t n);

/* A plain scalar as a boolean (PyYAML's forms): 0 and *out, or -1. */
int yn_bool(const char *text, int *out);

/* Every plain scalar of the tree the C side reads as a number or a boolean, as one JSON object
 * from dotted path to value (`taga resolve --numbers`; the tests compare it with PyYAML). */
int yn_dump_numbers(FILE *f, const ynode *root);

#endif
