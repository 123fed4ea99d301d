/* lineio.c -- line reader over a file descriptor or a memory buffer. */
#include "io/lineio.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/err.h"
#include "base/hash.h"

#define LINEIO_CAP (4 * (size_t)FCSIM_MAX_LINE)
/* Bytes asked of each read: the buffer holds the longest line, but reads
 * this size keep the part of it in use small (each new page of it is a
 * page fault, 1.2 to 12 us on the benchmark machines, against some 2 us
 * for a read of 16 KiB from the page cache): 16 KiB for a file's first
 * MiB, then 64 KiB. */
#define LINEIO_READ_FIRST ((size_t)1 << 14)
#define LINEIO_READ ((size_t)1 << 16)
#define LINEIO_READ_SMALL_UPTO (1LL << 20)

/* The first buffer for a file of `size` bytes (-1: not known): room for a
 * small file whole (and the read that finds its end), else LINEIO_CAP; a
 * buffer that fills grows to LINEIO_CAP (refill).  A small one comes from
 * memory malloc already has, not a fresh mapping. */
static size_t first_cap(long long size)
{
    return size >= 0 && size < (long long)LINEIO_CAP / 2 ? (size_t)size + 64
                                                          : LINEIO_CAP;
}

size_t lineio_find_cr(const char *base, size_t from, size_t to)
{
    const char *p = from < to ? memchr(base + from, '\r', to - from) : NULL;
    return p ? (size_t)(p - base) : LINEIO_NO_NUL;
}

void lineio_open_buffer(lineio *io, const char *data, size_t len,
                        const char *name)
{
    memset(io, 0, sizeof *io);
    io->name = name;
    io->fd = -1;
    io->mem = data ? data : "";
    io->mem_len = data ? len : 0;
    io->size = (long long)io->mem_len;
    io->nul = LINEIO_NO_NUL;
    if (io->mem_len > 0) {
        const char *z = memchr(io->mem, '\0', io->mem_len);
        if (z)
            io->nul = (size_t)(z - io->mem);
    }
    io->cr = lineio_find_cr(io->mem, 0, io->mem_len);
    io->mem_scan = io->mem_len;
    while (io->mem_scan > 0 && io->mem[io->mem_scan - 1] != '\n')
        io->mem_scan--;
}

/* The text of errno value e in buf (strerror_r: strerror may share one
 * buffer between threads); buf. */
static const char *errno_text(int e, char *buf, size_t size)
{
    if (strerror_r(e, buf, size) != 0)
        snprintf(buf, size, "error %d", e);
    return buf;
}

static const fcsim_memfile *memfs_find(const fcsim_memfs *fs, const char *path)
{
    size_t i;
    for (i = 0; i < fs->count; i++)
        if (fs->files[i].path && strcmp(fs->files[i].path, path) == 0)
            return &fs->files[i];
    return NULL;
}

/* May a `what` file be a pipe or a device (read as a stream)?  Only the
 * cycle, the per-step file and `fcsim map`'s points are; vehicle files
 * and tables must be regular files (a FIFO without a writer would block
 * the open). */
static int may_stream(const char *what)
{
    return strcmp(what, "cycle") == 0 || strcmp(what, "per-step") == 0 ||
           strcmp(what, "map points") == 0;
}

fcsim_status lineio_open(lineio *io, const char *path, const fcsim_memfs *fs,
                         const char *what, fcsim_error *err)
{
    char text[128];
    struct stat st;
    int fd;
    if (fs) {
        const fcsim_memfile *f = memfs_find(fs, path);
        if (!f)
            return err_set(err, FCSIM_EIO, path, 0, 0,
                           "cannot open %s file: no such file; check the path",
                           what);
        lineio_open_buffer(io, f->data, f->len, path);
        return FCSIM_OK;
    }
    memset(io, 0, sizeof *io);
    if (!may_stream(what) && stat(path, &st) == 0 && !S_ISREG(st.st_mode) &&
        !S_ISDIR(st.st_mode)) /* checked before open: a FIFO would block */
        return err_set(err, FCSIM_EIO, path, 0, 0,
                       "is a %s, not a regular file; a %s file must be a "
                       "regular file (copy it to one)",
                       S_ISFIFO(st.st_mode) ? "FIFO (named pipe)"
                                            : "device or special file",
                       what);
    if (may_stream(what) && strcmp(path, "-") == 0)
        fd = dup(STDIN_FILENO); /* "-": standard input, left open */
    else
        do
            fd = open(path, O_RDONLY);
        while (fd < 0 && errno == EINTR);
    if (fd < 0)
        return err_set(err, FCSIM_EIO, path, 0, 0,
                       "cannot open %s file: %s; check the path", what,
                       errno_text(errno, text, sizeof text));
    if (fstat(fd, &st) != 0)
        st.st_mode = 0; /* unknown: neither a folder nor a regular file */
    if (S_ISDIR(st.st_mode)) {
        close(fd);
        return err_set(err, FCSIM_EIO, path, 0, 0,
                       "is a folder, not a %s file; name the CSV/INI file "
                       "inside it",
                       what);
    }
    io->size = S_ISREG(st.st_mode) ? (long long)st.st_size : -1;
    io->cap = first_cap(io->size);
    io->buf = malloc(io->cap + 1); /* + the NUL after the data */
    if (!io->buf) {
        close(fd);
        return err_nomem(err, path);
    }
    io->buf[0] = '\0'; /* lineio_peek before the first read */
    io->name = path;
    io->fd = fd;
    io->nul = LINEIO_NO_NUL;
    io->cr = LINEIO_NO_NUL;
    if (S_ISREG(st.st_mode)) {
        io->hashing = 1;
        io->hash = HASH_FNV64_BASIS;
        filehash_id_of(&st, &io->id);
    }
    return FCSIM_OK;
}

void lineio_close(lineio *io)
{
    if (io->fd >= 0 && io->hashing && io->at_eof && io->pos == io->end &&
        io->nhashed == io->id.size) /* read whole, and no more than that */
        filehash_note(&io->id, io->hash);
    if (io->fd >= 0)
        close(io->fd);
    free(io->buf);
    free(io->tail);
    io->fd = -1;
    io->buf = NULL;
    io->tail = NULL;
}

long long lineio_offset(const lineio *io)
{
    return io->fd < 0 ? (long long)io->mem_pos
                      : io->nread - (long long)(io->end - io->pos);
}

/* Refill the file buffer; -1 on read error. */
static int refill(lineio *io, fcsim_error *err)
{
    ssize_t n;
    size_t want;
    if (io->pos > 0) {
        memmove(io->buf, io->buf + io->pos, io->end - io->pos);
        io->end -= io->pos;
        if (io->nul != LINEIO_NO_NUL) /* a NUL in a read line was an error */
            io->nul = io->nul >= io->pos ? io->nul - io->pos : LINEIO_NO_NUL;
        if (io->cr != LINEIO_NO_NUL) /* never before pos (lineio_next) */
            io->cr -= io->pos;
        io->pos = 0;
        io->hashed = 0; /* it was pos: the lines returned are hashed */
    }
    if (io->cap < LINEIO_CAP && (io->end == io->cap || io->nread > io->size)) {
        /* a file longer than it was when opened: the full buffer */
        char *b = realloc(io->buf, LINEIO_CAP + 1);
        if (!b) {
            err_nomem(err, io->name);
            return -1;
        }
        io->buf = b;
        io->cap = LINEIO_CAP;
    }
    want = io->nread < LINEIO_READ_SMALL_UPTO ? LINEIO_READ_FIRST : LINEIO_READ;
    do
        n = read(io->fd, io->buf + io->end,
                 io->cap - io->end < want ? io->cap - io->end : want);
    while (n < 0 && errno == EINTR);
    if (n < 0) {
        char text[128];
        err_set(err, FCSIM_EIO, io->name, io->lineno + 1, 0,
                "cannot read: %s", errno_text(errno, text, sizeof text));
        return -1;
    }
    if (n == 0)
        io->at_eof = 1;
    if (n > 0 && io->nul == LINEIO_NO_NUL) { /* once per block, not per line */
        const char *z = memchr(io->buf + io->end, '\0', (size_t)n);
        if (z)
            io->nul = (size_t)(z - io->buf);
    }
    if (n > 0 && io->cr == LINEIO_NO_NUL) /* likewise */
        io->cr = lineio_find_cr(io->buf, io->end, io->end + (size_t)n);
    io->end += (size_t)n;
    io->nread += n;
    io->buf[io->end] = '\0'; /* ends an unterminated last line */
    return 0;
}

/* Find the next raw line (terminator excluded); 1, 0 at end, -1 error. */
static int next_raw(lineio *io, const char **line, size_t *len,
                    fcsim_error *err)
{
    if (io->fd < 0) {
        const char *p, *start = io->mem + io->mem_pos;
        size_t rest = io->mem_len - io->mem_pos;
        if (rest == 0)
            return 0;
        p = memchr(start, '\n', rest);
        *line = start;
        *len = p ? (size_t)(p - start) : rest;
        io->mem_pos += p ? *len + 1 : rest;
        return 1;
    }
    for (;;) {
        const char *start = io->buf + io->pos;
        size_t rest = io->end - io->pos;
        const char *p = memchr(start, '\n', rest);
        if (p) {
            *line = start;
            *len = (size_t)(p - start);
            io->pos += *len + 1;
            lineio_hash_to_pos(io);
            return 1;
        }
        if (io->at_eof) {
            if (rest == 0)
                return 0;
            *line = start;
            *len = rest;
            io->pos = io->end;
            lineio_hash_to_pos(io);
            return 1;
        }
        if (rest > (size_t)FCSIM_MAX_LINE + 1) {
            err_set(err, FCSIM_EINPUT, io->name, io->lineno + 1, 0,
                    "line is longer than %d bytes (the limit); is this a "
                    "text file with one record per line?",
                    FCSIM_MAX_LINE);
            return -1;
        }
        if (refill(io, err) < 0)
            return -1;
    }
}

/* The last line of a buffer that does not end with a newline, copied
 * with a NUL after it (the promise of lineio_next); 1 or -1. */
static int copy_tail(lineio *io, const char **line, size_t len,
                     fcsim_error *err)
{
    free(io->tail);
    io->tail = malloc(len + 1);
    if (!io->tail) {
        err_nomem(err, io->name);
        return -1;
    }
    memcpy(io->tail, *line, len);
    io->tail[len] = '\0';
    *line = io->tail;
    return 1;
}

/* Does the raw line just read hold a '\r'?  Moves io->cr past it. */
static int line_has_cr(lineio *io, const char *line, size_t len)
{
    const char *base;
    if (io->cr == LINEIO_NO_NUL)
        return 0;
    base = io->fd < 0 ? io->mem : io->buf;
    if (io->cr >= (size_t)(line - base) + len)
        return 0;
    io->cr = io->fd < 0 ? lineio_find_cr(base, io->mem_pos, io->mem_len)
                        : lineio_find_cr(base, io->pos, io->end); /* the next one */
    return 1;
}

int lineio_next(lineio *io, const char **line, size_t *len, fcsim_error *err)
{
    const char *nul, *cr;
    int r = next_raw(io, line, len, err);
    if (r <= 0)
        return r;
    io->lineno++;
    if (line_has_cr(io, *line, *len)) { /* most lines have none */
        if ((*line)[*len - 1] == '\r')
            (*len)--;
        if (*len > 0 && (cr = memchr(*line, '\r', *len)) != NULL) {
            err_set(err, FCSIM_EINPUT, io->name, io->lineno,
                    (long)(cr - *line) + 1,
                    "carriage return inside a line: the file has old Mac "
                    "(bare CR) line endings; convert it with tr '\\r' '\\n' "
                    "< OLD > NEW");
            return -1;
        }
    }
    if (io->lineno == 1) {
        const unsigned char *u = (const unsigned char *)*line;
        if (*len >= 2 && ((u[0] == 0xFF && u[1] == 0xFE) ||
                          (u[0] == 0xFE && u[1] == 0xFF))) {
            err_set(err, FCSIM_EINPUT, io->name, 1, 1,
                    "file is UTF-16 encoded; save it as UTF-8 or ASCII text");
            return -1;
        }
        if (*len >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF) {
            *line += 3;
            *len -= 3;
        }
    }
    if (*len > (size_t)FCSIM_MAX_LINE) {
        err_set(err, FCSIM_EINPUT, io->name, io->lineno, 0,
                "line is longer than %d bytes (the limit); is this a text "
                "file with one record per line?",
                FCSIM_MAX_LINE);
        return -1;
    }
    nul = io->nul == LINEIO_NO_NUL ? NULL
                                   : (io->fd < 0 ? io->mem : io->buf) + io->nul;
    if (nul && nul >= *line && nul < *line + *len) {
        err_set(err, FCSIM_EINPUT, io->name, io->lineno,
                (long)(nul - *line) + 1,
                "NUL byte in a text file; the file is binary or corrupt, "
                "save it as plain text");
        return -1;
    }
    if (io->fd < 0 && *line + *len == io->mem + io->mem_len)
        return copy_tail(io, line, *len, err); /* nothing after it */
    return 1;
}
