/* output.h: files of a run (output.c). */
#ifndef TAGA_OUTPUT_H
#define TAGA_OUTPUT_H

#include <jansson.h>
#include <stdio.h>

#include "atomicfile.h"
#include "run.h"

struct tg_outdir_s;

typedef struct {
    char dir[4096];          /* where the files are written: the temporary folder of --out */
    FILE *trace;             /* where trace rows go: trace_file.f (or a memory stream), NULL for none */
    atomic_file trace_file;  /* trace.csv, written as trace.csv.part until the run ends */
    char *tbuf;              /* trace's stdio buffer */
    struct tg_outdir_s *od;  /* the lock and the folder swap (outdir.h) */
    int sync;                /* fsync every file and folder (output_open's sync) */
    unsigned char *keep;     /* --trace-columns: 1 for each column written; NULL: every column */
    char **names, *header;   /* the full header's column names (into header), ncol of them */
    int ncol;
    char *line;              /* a trace row being formatted (output_trace_row) */
    int trace_oom;           /* no room for line: output_finish fails */
} tg_output;

/* Locks dir (exit 1 when another run holds it) and opens the run's files in its temporary
 * folder. output_finish writes the others and puts them in place, each whole or not at all
 * (atomicfile.h), summary.json last; output_abort (always called last) releases. sync: 0 leaves
 * the fsyncs out (taga run --no-sync). */
int output_open(tg_output *o, const char *dir, int trace, int sync, yt_error *err);
void output_trace_header(tg_output *o, const tg_params *p);
void output_trace_row(tg_output *o, const tg_sim *s);
/* The trace written so far (flushed first; caller frees), the header alone as this run would
 * write it, and rows written as they are (a loaded state's trace). */
char *output_trace_text(tg_output *o, size_t *len);
char *output_trace_header_text(const tg_params *p, size_t *len);
int output_trace_raw(tg_output *o, const char *text, size_t len);
/* taga run --trace-columns LIST: write only the columns LIST names (comma-separated names of the
 * full header), in the header's order, each value formatted as in the full trace. -1 with a
 * message for a name that is not a column. Called after output_open, before the header. */
int output_trace_select(tg_output *o, const tg_params *p, const char *list, yt_error *err);
int output_finish(tg_output *o, const tg_sim *s, const ynode *resolved, json_t *summary, yt_error *err);
void output_abort(tg_output *o);

#endif
