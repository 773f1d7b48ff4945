/* outcheck.c: a command's outputs checked before it starts (see include/outcheck.h). */
#include "outcheck.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define OC_PATH 8192

/* A file's identity: device and inode when it exists, and its resolved path. */
typedef struct {
    int exists;
    dev_t dev;
    ino_t ino;
    char real[OC_PATH];
} ident;

/* The folder part of path ("." when it has none, "/" for a file at the root). */
static void folder_of(const char *path, char *dir, size_t n)
{
    const char *slash = strrchr(path, '/');
    if (!slash) snprintf(dir, n, ".");
    else if (slash == path) snprintf(dir, n, "/");
    else snprintf(dir, n, "%.*s", (int)(slash - path), path);
}

/* path with its folders resolved (realpath), as far as they exist; the rest as written. */
static void resolve(const char *path, char *out, size_t n)
{
    char buf[PATH_MAX];
    if (realpath(path, buf)) {
        snprintf(out, n, "%s", buf);
        return;
    }
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    char dir[OC_PATH], rd[OC_PATH];
    folder_of(path, dir, sizeof dir);
    if (strlen(dir) < strlen(path)) resolve(dir, rd, sizeof rd);
    else snprintf(rd, sizeof rd, "%s", dir);
    size_t l = strlen(rd);
    snprintf(out, n, "%.4000s%s%.4000s", rd, l && rd[l - 1] == '/' ? "" : "/", base);
}

/* follow: an input is the file it names (stat); an output is its path itself (lstat). */
static void identify(const char *path, int follow, ident *id)
{
    struct stat st;
    id->exists = (follow ? stat(path, &st) : lstat(path, &st)) == 0;
    if (id->exists) {
        id->dev = st.st_dev;
        id->ino = st.st_ino;
    }
    resolve(path, id->real, sizeof id->real);
}

static int same(const ident *a, const ident *b)
{
    if (a->exists && b->exists) return a->dev == b->dev && a->ino == b->ino;
    return !strcmp(a->real, b->real);
}

/* What is at the output's path must be nothing or a regular file. */
static int target_ok(const oc_output *o, yt_error *err)
{
    const char *p = o->path;
    size_t len = strlen(p);
    if (!len) {
        yt_fail(err, "%s '': an empty path (name the file to write)", o->what);
        return -1;
    }
    if (p[len - 1] == '/') {
        yt_fail(err, "%s %s: ends with '/', a folder's name (an output is a file: name one inside it)", o->what, p);
        return -1;
    }
    struct stat st;
    if (lstat(p, &st) == 0) {
        const char *why = S_ISREG(st.st_mode) ? NULL
                          : S_ISLNK(st.st_mode) ? "is a symbolic link (an output is written aside and renamed over its "
                                                  "path, which would replace the link, not the file it names: give "
                                                  "that file's own path)"
                          : S_ISDIR(st.st_mode) ? "is a folder (an output is a file: name one inside it)"
                          : S_ISFIFO(st.st_mode) ? "is a FIFO, not a regular file (an output replaces only a regular file)"
                          : S_ISSOCK(st.st_mode) ? "is a socket, not a regular file (an output replaces only a regular "
                                                   "file)"
                                                 : "is a device, not a regular file (an output replaces only a regular "
                                                   "file)";
        if (!why) return 0;
        yt_fail(err, "%s %s: %s", o->what, p, why);
        return -1;
    }
    if (errno == ENOENT || errno == ENOTDIR) {
        if (!(o->flags & OC_NAMED)) return 0; /* in --out, which the command makes (or refuses) */
        char dir[OC_PATH];
        folder_of(p, dir, sizeof dir);
        int missing = stat(dir, &st) != 0;
        if (missing || !S_ISDIR(st.st_mode)) {
            yt_fail(err, "%s %s: its folder %s %s", o->what, p, dir,
                    missing ? "does not exist (create it first)" : "is not a folder");
            return -1;
        }
        return 0;
    }
    yt_fail(err, "%s %s: %s", o->what, p, strerror(errno));
    return -1;
}

int outcheck(const oc_output *out, int nout, const oc_input *in, int nin, yt_error *err)
{
    for (int i = 0; i < nout; i++)
        if (target_ok(&out[i], err)) return -1;
    ident *io = calloc((size_t)(nout + nin) + 1, sizeof *io);
    if (!io) {
        yt_fail(err, "out of memory");
        return -1;
    }
    ident *ii = io + nout;
    for (int i = 0; i < nout; i++) identify(out[i].path, 0, &io[i]);
    for (int j = 0; j < nin; j++) identify(in[j].path, 1, &ii[j]);
    int rc = 0;
    for (int i = 0; i < nout && !rc; i++) {
        for (int j = 0; j < nin && !rc; j++)
            if (same(&io[i], &ii[j])) {
                yt_fail(err, "%s %s: is %s %s, which this run reads (an output must not replace an input of its "
                        "run)", out[i].what, out[i].path, in[j].what, in[j].path);
                rc = -1;
            }
        for (int k = 0; k < i && !rc; k++)
            if (same(&io[i], &io[k])) {
                yt_fail(err, "%s %s: is also written as %s %s (two outputs of one run must be two files)",
                        out[i].what, out[i].path, out[k].what, out[k].path);
                rc = -1;
            }
    }
    free(io);
    return rc;
}
