/*
** csv.h - the one reader of hevsim's comma-separated text: drive cycles (CSV
** and the EPA's blank-separated schedule text), HPPC records, and any hevsim
** CSV (`hevsim plot`). No quoting: hevsim neither writes nor needs it.
**
** Three levels, each usable alone:
**  - hev_csv_text_load: a whole file into memory, saying what failed (open,
**    read) without wording it, so each format keeps its own message;
**  - hev_csv_reader: the text line by line, each line split into located
**    fields (1-based line and byte column) by a dialect: which blanks are
**    trimmed, whether blanks also separate fields, comment and blank lines,
**    a UTF-8 byte-order mark, a line-length limit;
**  - hev_csv_table: a header row of names, then rows of as many fields, read
**    into columns of doubles (a column whose first value is not a number is
**    a text column, kept by name only), with located errors.
** hev_csv_number converts a field the same way for all of them.
**
** Errors read "file:line:col: column: what is wrong" (hev_error_format).
*/
#ifndef HEVSIM_CSV_H
#define HEVSIM_CSV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- a file's bytes ------------------------------------------------------ */

typedef struct hev_csv_text {
    char *s;        /* the bytes read, NUL-terminated; NULL if the open failed */
    size_t len;     /* bytes read (the file may hold NUL bytes of its own) */
    int open_errno; /* errno of a failed open (EISDIR for a directory), else 0 */
    bool not_regular; /* the path is a named pipe, device or socket: not opened */
    int read_errno; /* errno of a read that failed after len bytes, else 0 */
} hev_csv_text;

/*
** Reads the file at path. Only a regular file is read: a directory, named
** pipe, device or socket is refused before any read (a pipe with no writer
** would block forever). HEV_OK (check t->read_errno: the bytes before a
** failed read are kept), HEV_ERR_IO when it cannot be opened (t->open_errno,
** t->not_regular), HEV_ERR_NOMEM. Sets no message: the caller words it for
** its format, with hev_csv_text_why for a failed open.
*/
hev_status hev_csv_text_load(const char *path, hev_csv_text *t);
/* Why the open failed, in words: "is a directory", "not a regular file (a
** named pipe, device or socket)", or strerror(open_errno). */
const char *hev_csv_text_why(const hev_csv_text *t);
void hev_csv_text_free(hev_csv_text *t);
/*
** hev_csv_text_load with its two failures worded in err: a file that cannot
** be opened ("<verb>: why", verb e.g. "cannot open") and out of memory.
** HEV_OK leaves t->read_errno for the caller's format to judge.
*/
hev_status hev_csv_text_load_err(const char *path, hev_csv_text *t, const char *verb,
                                 hev_error *err);

/* ---- lines and fields ---------------------------------------------------- */

typedef struct hev_csv_dialect {
    const char *lead;  /* blanks skipped before a field and a line (e.g. " \t") */
    const char *trail; /* blanks trimmed after a field and a line (e.g. " \t\r") */
    bool blank_sep;    /* runs of `lead` blanks separate fields as commas do (EPA
                          text); fields are then never empty nor trimmed, a
                          trailing comma is ignored, an empty field between
                          commas is reported in empty_col */
    bool trim_line;    /* split the line without its trailing `trail` blanks (an
                          empty last field sits right after its comma); else the
                          whole line, each field trimmed on its own */
    char comment;      /* skip a line whose first non-blank byte is this; 0: none */
    bool skip_blank;   /* skip lines of blanks only; else return them (blank) */
    bool bom;          /* drop a UTF-8 byte-order mark opening line 1 (after the
                          blank and comment tests; columns count from after it) */
    int max_line;      /* > 0: read lines as fgets into a buffer of max_line + 1
                          bytes: a line of max_line bytes or more (its LF not
                          counted) is HEV_ERR_PARSE "line too long" at column 1 */
} hev_csv_dialect;

/* One field of a line: bytes [s, s + len) of the line, not NUL-terminated. */
typedef struct hev_csv_field {
    const char *s;
    int len;
    int col; /* 1-based byte column of s (of where it would be, if empty) */
} hev_csv_field;

/*
** A line-by-line reader over text held by the caller (which must outlive
** it). A line ends at LF; its text excludes the LF, any CRs before it, and
** anything from a NUL byte on (as C string readers did).
*/
typedef struct hev_csv_reader {
    /* the current line, valid until the next hev_csv_next */
    int line;             /* its number, 1-based (every line counts); at the end:
                             the number of lines in the text */
    const char *text;     /* its bytes */
    int len;              /* its length without trailing `trail` blanks */
    int full_len;         /* its length with them */
    bool blank;           /* nothing but blanks (seen only without skip_blank) */
    int nfield;           /* its fields (0 for a blank line) */
    hev_csv_field *field; /* nfield fields */
    int empty_col;        /* blank_sep: column of the first empty field, else 0 */
    hev_status status;    /* HEV_OK, or why hev_csv_next stopped early */
    /* private */
    const char *file_;
    hev_csv_dialect d_;
    const char *pos_, *end_;
    int cap_;
} hev_csv_reader;

/* Starts reading text[0, len); file names it in messages. */
void hev_csv_reader_init(hev_csv_reader *r, const char *file, const char *text, size_t len,
                         const hev_csv_dialect *d);
/* Next line that is not skipped: true if there is one; false at the end or
** on an error (r->status, err: "line too long", out of memory). */
bool hev_csv_next(hev_csv_reader *r, hev_error *err);
void hev_csv_reader_free(hev_csv_reader *r);

/* What a field holds as a number. */
typedef enum hev_csv_num {
    HEV_CSV_NUM_OK = 0,    /* a finite number, the whole field */
    HEV_CSV_NUM_NONE,      /* empty, or not a number from end to end */
    HEV_CSV_NUM_NONFINITE, /* a number that is not finite: nan, inf, overflow */
    HEV_CSV_NUM_TINY       /* a finite number that underflowed (strtod's ERANGE) */
} hev_csv_num;

/* Converts a field with strtod (C locale); *x gets the value unless NONE. */
hev_csv_num hev_csv_number(const hev_csv_field *f, double *x);

/* ---- a table of named columns ------------------------------------------- */

#define HEV_CSV_MAX_COLUMNS 512

typedef struct hev_csv_column {
    char *name;                /* header name, e.g. "engine_power_w" */
    int header_col;            /* 1-based byte column of the name in the header */
    bool numeric;              /* false: text column (its values are not kept) */
    int first_line, first_col; /* where its first value is (1-based) */
    double *v;                 /* nrow values when numeric, else NULL */
} hev_csv_column;

typedef struct hev_csv_table {
    char file[512]; /* as given, for messages */
    int ncol;
    int nrow;
    hev_csv_column *col;
} hev_csv_table;

/*
** Reads a table: the first line names the columns (up to
** HEV_CSV_MAX_COLUMNS, none empty, repeated or a number), every further
** line has as many comma-separated fields; blanks (isspace) around fields
** are trimmed; blank lines after the header are skipped, none may precede
** it; lines starting with '#' are comments, skipped (hev_csv_write_meta's). The first row decides which columns are
** numeric (a number, even nan or inf): their every value must then be a
** finite number. Errors: HEV_ERR_PARSE "file:line:col: column: what",
** HEV_ERR_IO, HEV_ERR_NOMEM. On failure t holds nothing.
*/
hev_status hev_csv_table_read(const char *path, hev_csv_table *t, hev_error *err);
/* The same from text[0, len) in memory; file names it in messages. */
hev_status hev_csv_table_parse(const char *file, const char *text, size_t len,
                               hev_csv_table *t, hev_error *err);
void hev_csv_table_free(hev_csv_table *t);
/* Index of the column called name, or -1. */
int hev_csv_table_find(const hev_csv_table *t, const char *name);

/* ---- what every CSV hevsim writes starts with ------------------------- */

/*
** The comment lines opening every CSV hevsim writes (the series of a run,
** a sweep, a resampled cycle, an HPPC record, the examples' series):
**   # hevsim VERSION
**   # vehicle: NAME        (or the pack, for an HPPC record)
**   # cycle: NAME
**   # mode: backward|forward
**   # ems: NAME
**   # dt: S s
** A field that does not apply (a cycle has no vehicle) reads "-" (NULL
** here; dt <= 0: "-"). Control characters in names are written as '?', so
** a name cannot end the comment line. Every reader of hevsim's CSV (cycles,
** HPPC records, hev_csv_table_read, so `hevsim plot`) skips '#' lines.
*/
typedef struct hev_csv_meta {
    const char *vehicle, *cycle, *mode, *ems;
    double dt; /* s */
} hev_csv_meta;
void hev_csv_write_meta(FILE *f, const hev_csv_meta *m);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_CSV_H */
