/* output.c: trace.csv, events.csv, summary.json and params.resolved.yaml.
 *
 * The run holds the lock of its --out folder and writes into a temporary sibling folder
 * (outdir.c), every file as NAME.part, renamed when the run has ended, summary.json last, each
 * synced to disk (atomicfile.c); then that folder replaces --out in one rename. An interrupted
 * run never leaves a file that looks complete, and --out keeps the previous whole run until then.
 */
#include "output.h"

#include <stdlib.h>
#include <string.h>

#include "atomicfile.h"
#include "body.h"
#include "fmtg.h"
#include "grow.h"
#include "outdir.h"
#include "schedule.h"
#include "torque.h"

static const char *FILES[] = { "trace.csv", "events.csv", "params.resolved.yaml", "summary.json" };
#define NFILES 4
#define ROW_VALUE_MAX 64 /* room for one formatted value of a row */

static void file_path(const tg_output *o, const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s/%s", o->dir, name);
}

int output_open(tg_output *o, const char *dir, int trace, int sync, yt_error *err)
{
    memset(o, 0, sizeof *o);
    o->sync = sync;
    o->od = calloc(1, sizeof *o->od);
    if (!o->od) return -1;
    if (outdir_begin(o->od, dir, FILES, NFILES, sync, err)) {
        free(o->od);
        o->od = NULL;
        return -1;
    }
    snprintf(o->dir, sizeof o->dir, "%.4000s", o->od->tmp);
    char path[4200];
    if (trace) {
        file_path(o, "trace.csv", path, sizeof path);
        yt_error inner = { { 0 } };
        if (atomic_open(&o->trace_file, path, sync, &inner)) {
            yt_fail(err, "--out %s: %s", dir, inner.msg);
            output_abort(o);
            return -1;
        }
        o->trace = o->trace_file.f;
        o->tbuf = malloc(1 << 20);
        if (o->tbuf) setvbuf(o->trace, o->tbuf, _IOFBF, 1 << 20);
    }
    return 0;
}

void output_trace_header(tg_output *o, const tg_params *p)
{
    FILE *f = o->trace;
    if (!f) return;
    if (o->keep) {
        int written = 0;
        for (int c = 0; c < o->ncol; c++)
            if (o->keep[c]) fprintf(f, "%s%s", written++ ? "," : "", o->names[c]);
        fputc('\n', f);
        return;
    }
    fprintf(f, "t");
    for (int i = 0; i < p->nseg; i++) {
        const char *n = p->seg[i].name;
        fprintf(f, ",%s_x,%s_y,%s_th,%s_top_x,%s_top_y,%s_bot_x,%s_bot_y", n, n, n, n, n, n, n);
    }
    fprintf(f, ",cog_x,cog_y,cop_x,cop_y,phi,dphi,phi_sensed,dphi_sensed,state,r_on,l_on");
    for (int i = 0; i < p->nneuron; i++) fprintf(f, ",y_%s", p->neuron[i]);
    for (int i = 0; i < p->nneuron; i++) fprintf(f, ",S_%s", p->neuron[i]);
    for (int m = 0; m < p->nmuscle; m++) fprintf(f, ",Tm_%s", p->muscle[m].name);
    for (int j = 0; j < p->njoint; j++) {
        const char *n = p->joint[j].name;
        fprintf(f, ",T_%s,Tr_%s,Ti_%s,Tp_%s,th_%s", n, n, n, n, n);
    }
    fprintf(f, ",grf_r_x,grf_r_y,grf_l_x,grf_l_y");
    for (int c = 0; c < p->ncontact; c++) fprintf(f, ",F_%s_x,F_%s_y", p->contact[c].name, p->contact[c].name);
    for (int i = 0; i < p->nsched; i++) fprintf(f, ",sched_%s", p->sched[i].name);
    /* the always-on viscosity's share of Tp, for the joints that have one (Taga 1995 b1, b2) */
    for (int j = 0; j < p->njoint; j++)
        if (p->joint[j].viscosity != 0) fprintf(f, ",Tv_%s", p->joint[j].name);
    fputc('\n', f);
}

char *output_trace_text(tg_output *o, size_t *len)
{
    if (!o->trace || !o->trace_file.f || fflush(o->trace)) return NULL;
    FILE *f = fopen(o->trace_file.part, "rb");
    if (!f) return NULL;
    char *text = NULL;
    size_t n = 0, cap = 0; /* bytes allocated: room for 64 KiB more and the terminating zero */
    for (;;) {
        char *b = grow_to(text, &cap, n + 65536 + 1, 1, (1 << 20) + 1);
        if (!b) { free(text); fclose(f); return NULL; }
        text = b;
        size_t r = fread(text + n, 1, cap - 1 - n, f);
        n += r;
        if (r == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) { free(text); return NULL; }
    text[n] = 0;
    *len = n;
    return text;
}

char *output_trace_header_text(const tg_params *p, size_t *len)
{
    tg_output tmp;
    memset(&tmp, 0, sizeof tmp);
    char *text = NULL;
    tmp.trace = open_memstream(&text, len);
    if (!tmp.trace) return NULL;
    output_trace_header(&tmp, p);
    if (fclose(tmp.trace)) { free(text); return NULL; }
    return text;
}

/* The number of columns a header line of hl bytes names (one more than its commas). */
static size_t header_ncol(const char *h, size_t hl)
{
    size_t n = 1;
    for (size_t i = 0; i < hl; i++) n += h[i] == ',';
    return n;
}

int output_trace_select(tg_output *o, const tg_params *p, const char *list, yt_error *err)
{
    size_t hl = 0;
    char *h = output_trace_header_text(p, &hl);
    if (!h) { yt_fail(err, "out of memory"); return -1; }
    if (hl && h[hl - 1] == '\n') h[--hl] = 0;
    size_t n = header_ncol(h, hl);
    o->names = calloc(n, sizeof *o->names);
    o->keep = calloc(n, 1);
    char *want = strdup(list);
    if (!o->names || !o->keep || !want) { free(h); free(want); yt_fail(err, "out of memory"); return -1; }
    o->header = h;
    o->ncol = 0;
    for (char *save = NULL, *c = strtok_r(h, ",", &save); c; c = strtok_r(NULL, ",", &save)) o->names[o->ncol++] = c;
    int rc = 0, nkept = 0;
    for (char *save = NULL, *w = strtok_r(want, ",", &save); w && !rc; w = strtok_r(NULL, ",", &save)) {
        int found = 0;
        for (int c = 0; c < o->ncol; c++)
            if (!strcmp(o->names[c], w)) { nkept += !o->keep[c]; o->keep[c] = 1; found = 1; }
        if (!found) {
            yt_fail(err, "--trace-columns: no trace column '%.200s' in this run (the columns are trace.csv's header)", w);
            rc = -1;
        }
    }
    if (!rc && !nkept) {
        yt_fail(err, "--trace-columns: no column named (a comma-separated list of trace.csv's column names)");
        rc = -1;
    }
    free(want);
    return rc;
}

int output_trace_raw(tg_output *o, const char *text, size_t len)
{
    if (!o->trace) return 0;
    return fwrite(text, 1, len, o->trace) == len ? 0 : -1;
}

/* A trace row in the making: each value is formatted into line (fmtg.c for "%.9g", printf's
 * text byte for byte) when its column is kept (every column without --trace-columns), a comma
 * before all but the row's first written value; the row goes out in one fwrite. */
typedef struct {
    char *line;
    size_t len;
    const unsigned char *keep; /* NULL: every column */
    int col, written;
} row_put;

static int put_open(row_put *r)
{
    if (!r->keep || r->keep[r->col]) {
        if (r->written++) r->line[r->len++] = ',';
        return 1;
    }
    r->col++;
    return 0;
}

static void put_g9(row_put *r, double v)
{
    if (!put_open(r)) return;
    r->len += (size_t)fmt_g9(r->line + r->len, v);
    r->col++;
}

static void put_fmt(row_put *r, const char *fmt, double v)
{
    if (!put_open(r)) return;
    r->len += (size_t)snprintf(r->line + r->len, ROW_VALUE_MAX, fmt, v);
    r->col++;
}

static void put_d(row_put *r, int v)
{
    if (!put_open(r)) return;
    r->len += (size_t)snprintf(r->line + r->len, ROW_VALUE_MAX, "%d", v);
    r->col++;
}

/* The number of trace columns, from the header that names them (0 when out of memory). */
static size_t trace_ncol(const tg_params *p)
{
    size_t hl = 0;
    char *h = output_trace_header_text(p, &hl);
    if (!h) return 0;
    size_t n = header_ncol(h, hl);
    free(h);
    return n;
}

void output_trace_row(tg_output *o, const tg_sim *s)
{
    FILE *f = o->trace;
    if (!f || o->trace_oom) return;
    const tg_params *p = s->p;
    const tg_sense *se = &s->s;
    if (!o->line) {
        size_t ncol = trace_ncol(p);
        o->line = ncol ? malloc(ncol * (ROW_VALUE_MAX + 1) + 2) : NULL;
        if (!o->line) { /* out of memory: output_finish fails the run */
            o->trace_oom = 1;
            return;
        }
    }
    row_put r = { o->line, 0, o->keep, 0, 0 };
    put_fmt(&r, "%.6f", s->t);
    for (int i = 0; i < p->nseg; i++) {
        const dReal *x = dBodyGetPosition(s->body[i]);
        double a[2], b[2];
        body_point(s, i, 0, a);
        body_point(s, i, 1, b);
        double v[7] = { x[0], x[1], s->th_raw[i], a[0], a[1], b[0], b[1] };
        for (int k = 0; k < 7; k++) put_g9(&r, v[k]);
    }
    double sv[8] = { se->cog[0], se->cog[1], se->cop[0], se->cop[1], se->phi_meas, se->dphi_meas, se->phi, se->dphi };
    for (int k = 0; k < 8; k++) put_g9(&r, sv[k]);
    put_d(&r, se->state);
    put_d(&r, se->on[0]);
    put_d(&r, se->on[1]);
    for (int i = 0; i < p->nneuron; i++) put_g9(&r, s->y[i]);
    for (int i = 0; i < p->nneuron; i++) put_g9(&r, s->S[i]);
    for (int m = 0; m < p->nmuscle; m++) put_g9(&r, s->Tm[m]);
    for (int j = 0; j < p->njoint; j++) {
        double v[5] = { s->Tj[j], s->Tr[j], s->Ti[j], s->Tp[j], se->jth[j] };
        for (int k = 0; k < 5; k++) put_g9(&r, v[k]);
    }
    double grf[2][2] = { { 0, 0 }, { 0, 0 } }, cf[TG_MAX_CONTACT][2];
    memset(cf, 0, sizeof cf);
    for (int q = 0; q < s->nrec; q++) {
        int c = s->rec[q].contact;
        if (c < 0) continue;
        int k = p->contact[c].foot;
        grf[k][0] += s->rec[q].f[0];
        grf[k][1] += s->rec[q].f[1];
        cf[c][0] += s->rec[q].f[0];
        cf[c][1] += s->rec[q].f[1];
    }
    put_g9(&r, grf[0][0]);
    put_g9(&r, grf[0][1]);
    put_g9(&r, grf[1][0]);
    put_g9(&r, grf[1][1]);
    for (int c = 0; c < p->ncontact; c++) {
        put_g9(&r, cf[c][0]);
        put_g9(&r, cf[c][1]);
    }
    for (int i = 0; i < p->nsched; i++) put_fmt(&r, "%.12g", schedule_value(s, i));
    for (int j = 0; j < p->njoint; j++)
        if (p->joint[j].viscosity != 0) put_g9(&r, joint_viscosity_torque(&p->joint[j], se->jw[j]));
    r.line[r.len++] = '\n';
    fwrite(r.line, 1, r.len, f);
}

/* One of the run's files, whole (atomicfile.c). */
static int write_text(const tg_output *o, const char *name, const char *text, size_t len, yt_error *err)
{
    char path[4200];
    file_path(o, name, path, sizeof path);
    return atomic_write(path, text, len, o->sync, err);
}

int output_finish(tg_output *o, const tg_sim *s, const ynode *resolved, json_t *summary, yt_error *err)
{
    if (o->trace && o->trace_oom) {
        yt_fail(err, "out of memory writing trace.csv");
        return -1;
    }
    if (o->trace) {
        o->trace = NULL;
        int rc = atomic_commit(&o->trace_file, err); /* closes it, also on failure */
        free(o->tbuf);
        o->tbuf = NULL;
        if (rc) return -1;
    }
    /* events */
    size_t cap = 64 + s->nev * 100, len = 0;
    char *ev = malloc(cap);
    if (!ev) { yt_fail(err, "out of memory writing events.csv"); return -1; }
    len += (size_t)snprintf(ev, cap, "t,kind,detail\n");
    for (size_t i = 0; i < s->nev; i++)
        len += (size_t)snprintf(ev + len, cap - len, "%.6f,%s,%s\n", s->ev[i].t, s->ev[i].kind, s->ev[i].detail);
    int rc = write_text(o, "events.csv", ev, len, err);
    free(ev);
    if (rc) return -1;
    size_t ylen;
    char *y = yt_emit_string(resolved, 1, &ylen);
    if (!y) { yt_fail(err, "cannot emit the resolved parameters"); return -1; }
    static const char head[] = "# Fully resolved parameters of this run: `taga run` on this file alone reproduces it.\n";
    size_t hl = sizeof head - 1;
    char *full = malloc(hl + ylen + 1);
    if (!full) { free(y); yt_fail(err, "out of memory writing params.resolved.yaml"); return -1; }
    memcpy(full, head, hl);
    memcpy(full + hl, y, ylen);
    rc = write_text(o, "params.resolved.yaml", full, hl + ylen, err);
    free(full);
    free(y);
    if (rc) return -1;
    char *js = json_dumps(summary, JSON_INDENT(2) | JSON_REAL_PRECISION(10));
    if (!js) { yt_fail(err, "out of memory writing summary.json"); return -1; }
    size_t jl = strlen(js);
    char *jsn = malloc(jl + 2);
    if (!jsn) { free(js); yt_fail(err, "out of memory writing summary.json"); return -1; }
    memcpy(jsn, js, jl);
    jsn[jl] = '\n';
    rc = write_text(o, "summary.json", jsn, jl + 1, err);
    free(jsn);
    free(js);
    if (rc) return -1;
    return o->od ? outdir_commit(o->od, err) : 0;
}

void output_abort(tg_output *o)
{
    free(o->line);
    o->line = NULL;
    free(o->keep);
    free(o->names);
    free(o->header);
    o->keep = NULL;
    o->names = NULL;
    o->header = NULL;
    atomic_abort(&o->trace_file);
    o->trace = NULL;
    free(o->tbuf);
    o->tbuf = NULL;
    if (o->od) {
        outdir_end(o->od); /* after a failure the temporary folder goes; --out keeps what it had */
        free(o->od);
        o->od = NULL;
    }
}
