/* lineio.h -- line reader over a file or a buffer (internal).
 *
 * Yields lines without their terminator (LF or CRLF), numbered from 1.
 * A UTF-8 byte-order mark at the start is skipped.  Lines longer than
 * FCSIM_MAX_LINE bytes, NUL bytes and UTF-16 files are errors.  Files are
 * read in large blocks, so memory does not grow with the file. */
#ifndef FCSIM_LINEIO_H
#define FCSIM_LINEIO_H

#include <stddef.h>
#include <stdint.h>

#include "base/hash.h"
#include "fcsim.h"
#include "io/filehash.h"

#define LINEIO_NO_NUL ((size_t)-1)

typedef struct lineio {
    const char *name;   /* for messages; not owned */
    int fd;             /* -1 when reading from memory */
    const char *mem;    /* memory source */
    size_t mem_len, mem_pos;
    size_t mem_scan;    /* offset just past mem's last '\n' (0: none) */
    char *tail;         /* copy of an unterminated last line of mem, with
                           a NUL after it */
    char *buf;          /* file source: read buffer */
    size_t cap, pos, end;
    int at_eof;
    long long size;     /* bytes in the source; -1 when not known (a pipe) */
    size_t nul;         /* offset of the first NUL byte in mem or buf,
                           LINEIO_NO_NUL if none (searched per block) */
    size_t cr;          /* offset in mem or buf of the first '\r' at or
                           after the read position, LINEIO_NO_NUL if none
                           (searched per block: most files have none) */
    long lineno;        /* number of the line last returned */
    int hashing;        /* a regular file: its bytes are hashed as read */
    uint64_t hash;      /* FNV-1a 64 of the bytes before buf + hashed */
    size_t hashed;      /* offset in buf up to which hash covers */
    long long nhashed;  /* bytes hashed in all */
    long long nread;    /* bytes read from fd in all */
    filehash_id id;     /* the file's identity when opened */
} lineio;

/* Open `path` from the file system, or from `fs` when it is not NULL.
 * `what` says what the file is for ("cycle", "converter table"), used in
 * messages; for a cycle, per-step or map points file the path "-" reads
 * standard input (a duplicate of fd 0: closing the reader leaves it
 * open).  Returns FCSIM_OK, FCSIM_EIO (missing, unreadable, a folder),
 * FCSIM_ENOMEM.  `name` is kept as a pointer: it must outlive the reader. */
fcsim_status lineio_open(lineio *io, const char *path, const fcsim_memfs *fs,
                         const char *what, fcsim_error *err);

/* Read from a buffer that outlives the reader. */
void lineio_open_buffer(lineio *io, const char *data, size_t len,
                        const char *name);

/* Next line: 1 and (*line, *len) set; 0 at end of input; -1 on error
 * (err filled).  The line stays valid until the next call.  The byte
 * after it, (*line)[*len], can be read and is '\r', '\n' or '\0', so a
 * scanner may stop at the first byte it does not want instead of
 * checking the length as well. */
int lineio_next(lineio *io, const char **line, size_t *len, fcsim_error *err);

/* Reading a line in place (the cycle reader's fast path), without
 * lineio_next's copy of its checks: lineio_peek gives the unread bytes, or
 * NULL when none can be scanned in place; from the pointer on, every byte
 * up to the first '\n', '\r' or NUL can be read, and there is such a byte.
 * A scanner that finds a whole line there -- ending in '\n' (or "\r\n"),
 * no NUL and no other '\r' in it, at most FCSIM_MAX_LINE bytes before its
 * terminator, not the first line -- consumes it and its terminator, n
 * bytes, with lineio_take, as if lineio_next had returned it.  Any other
 * line is left to lineio_next (which reports its errors). */
static inline const char *lineio_peek(const lineio *io)
{
    if (io->fd >= 0)
        return io->buf + io->pos; /* buf[end] is a NUL */
    return io->mem_pos < io->mem_scan ? io->mem + io->mem_pos : NULL;
}

/* Offset in base of the first '\r' in [from, to), or LINEIO_NO_NUL. */
size_t lineio_find_cr(const char *base, size_t from, size_t to);

/* The hash carried over the bytes up to the read position: each line as
 * it is returned (the simulation of the rows before it overlaps). */
static inline void lineio_hash_to_pos(lineio *io)
{
    if (io->hashing) {
        io->hash = hash_fnv1a64_inline(io->hash, io->buf + io->hashed,
                                       io->pos - io->hashed);
        io->nhashed += (long long)(io->pos - io->hashed);
        io->hashed = io->pos;
    }
}

static inline void lineio_take(lineio *io, size_t n)
{
    io->lineno++;
    if (io->fd < 0) {
        io->mem_pos += n;
        if (io->cr < io->mem_pos) /* a CRLF line: the next '\r' */
            io->cr = lineio_find_cr(io->mem, io->mem_pos, io->mem_len);
    } else {
        io->pos += n;
        lineio_hash_to_pos(io);
        if (io->cr < io->pos)
            io->cr = lineio_find_cr(io->buf, io->pos, io->end);
    }
}

/* lineio_take of a line of a file being hashed (io->hashing) whose
 * bytes the caller hashed: h is the hash carried over them. */
static inline void lineio_take_hashed(lineio *io, size_t n, uint64_t h)
{
    io->lineno++;
    io->pos += n;
    io->hash = h;
    io->nhashed += (long long)n;
    io->hashed = io->pos;
    if (io->cr < io->pos)
        io->cr = lineio_find_cr(io->buf, io->pos, io->end);
}

/* Bytes of the source consumed so far (up to the read position). */
long long lineio_offset(const lineio *io);

/* Close; a regular file read to its end (every line returned, then 0)
 * leaves its hash for fcsim_file_hash (io/filehash.h). */
void lineio_close(lineio *io);

#endif
