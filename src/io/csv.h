/* csv.h -- CSV record reader (internal).
 *
 * Format: the first record is a header of column names; '#' lines
 * (after optional blanks) are comments; blank lines are skipped; LF or
 * CRLF; fields separated by ',', blanks around a field trimmed; a field
 * may be enclosed in double quotes ("" inside for one quote), which keeps
 * its blanks and commas; a quoted field cannot span lines. */
#ifndef FCSIM_CSV_H
#define FCSIM_CSV_H

#include "io/lineio.h"

typedef struct csv_field {
    const char *s;  /* NUL-terminated, unquoted */
    size_t len;
    long col;       /* 1-based byte column of the field's first byte */
} csv_field;

typedef struct csv_reader {
    lineio io;
    char *text;                   /* unquoted fields, NUL-separated */
    size_t text_cap;              /* bytes at text */
    csv_field field[FCSIM_MAX_FIELDS];
    size_t nfields;
    long line;                    /* line of the current record */
    long line_end_col;            /* column just past the line's end */
} csv_reader;

/* Open a CSV file (or memfs entry); see lineio_open. */
fcsim_status csv_open(csv_reader *r, const char *path, const fcsim_memfs *fs,
                      const char *what, fcsim_error *err);
fcsim_status csv_open_buffer(csv_reader *r, const char *data, size_t len,
                             const char *name, fcsim_error *err);
void csv_close(csv_reader *r);

/* Next record: 1 (fields in r->field), 0 at end, -1 error (err filled). */
int csv_next(csv_reader *r, fcsim_error *err);

/* The two halves of csv_next: the next line that is not blank or a
 * comment (1 and *line, r->line set; 0 at end; -1 error), and the split
 * of such a line into r->field (0 or -1). */
int csv_next_line(csv_reader *r, const char **line, size_t *len,
                  fcsim_error *err);
int csv_split(csv_reader *r, const char *line, size_t len, fcsim_error *err);

/* Column mapping of a header record.
 * names[0..n): the columns a file may have; required[i] non-zero when
 * column i must be present.  Sets index[i] to the field index of column i
 * or -1.  Unknown columns (unless their name starts with '_', which marks
 * a comment column) and duplicates are errors; the message names the
 * nearest valid column (util_nearest), or says that ',' separates fields
 * when the header is one field containing ';'.  Names match in any case
 * (`Time_S` is time_s).  Returns 0 or -1 (err filled). */
int csv_map_header(const csv_reader *r, const char *const *names,
                   const int *required, size_t n, int *index,
                   const char *what, fcsim_error *err);

/* Check that the current record has `n` fields (the header's count). */
int csv_check_width(const csv_reader *r, size_t n, fcsim_error *err);

/* Parse field f of the current record as a number; -1 with an error that
 * names the column `colname` on failure. */
int csv_number(const csv_reader *r, size_t f, const char *colname,
               double *out, fcsim_error *err);

#endif
