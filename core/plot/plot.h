/* plot.h — `lamsa plot`: figures drawn by gnuplot from lamsa's CSV output
 * (docs/cli.md, "plot").
 *
 * lamsa writes a gnuplot script beside the data and runs gnuplot on it.
 * The script names its data files relative to its own directory, so a user
 * can restyle and rerun it; lamsa passes the output file through the
 * gnuplot variables `fmt` and `out` (defaults inside the script).
 *
 * Every function that can reject input returns LSA_PLOT_OK, or
 * LSA_PLOT_BAD_INPUT / LSA_PLOT_INTERNAL with a message in `err` that
 * names the file (the CLI exits with 0, 2, 1). */
#ifndef LSA_PLOT_H
#define LSA_PLOT_H

#include <stddef.h>
#include <stdio.h>

#include "base/text.h"

enum { LSA_PLOT_OK = 0, LSA_PLOT_INTERNAL = 1, LSA_PLOT_BAD_INPUT = 2 };

/* ---- csv_table.c: a CSV file as text cells ---- */

typedef struct lsa_table {
    char *path;    /* as given                                           */
    size_t ncols;  /* header columns                                      */
    size_t nrows;  /* data rows (blank lines skipped)                     */
    char **header; /* ncols names                                         */
    char **cells;  /* nrows * ncols, row-major; "" for an empty cell      */
    int *lines;    /* each data row's line in the file (1-based)          */
} lsa_table;

/* Reads `path` (RFC 4180 quoting, LF or CRLF).  A row with a different
 * number of cells than the header is bad input. */
int lsa_table_read(lsa_table *t, const char *path, lsa_text *err);
void lsa_table_free(lsa_table *t);
/* The index of the column named exactly `name`, or -1. */
long lsa_table_column(const lsa_table *t, const char *name);
const char *lsa_table_cell(const lsa_table *t, size_t row, size_t col);
/* A cell as a finite number: 1; empty: 0 (*v = NaN); anything else: -1. */
int lsa_table_number(const lsa_table *t, size_t row, size_t col, double *v);
/* Column `col` as numbers in a malloc'd *out (NaN for empty cells), of
 * which *finite are numbers; a cell that is not a number is bad input. */
int lsa_table_numbers(const lsa_table *t, size_t col, double **out, size_t *finite, lsa_text *err);

/* ---- metric_names.c: the metrics of a sweep result ---- */

/* The metric's one-line description (NULL if `metric` is not one of
 * model.md §7's); *has_ratio: whether direct actuation has it too (and so the
 * sweep a ratio.<metric> column). */
const char *lsa_plot_metric_doc(const char *metric, int *has_ratio);
/* Appends "unknown metric 'X'; did you mean 'Y'?" (or the valid list). */
void lsa_plot_unknown_metric(lsa_text *err, const char *metric, int ratios_only);
/* The column "<system>.<metric>" (with or without a " [unit]"), or -1. */
long lsa_plot_metric_column(const lsa_table *t, const char *system, const char *metric);
/* "[W]" from "lamsa.P_max [W]": a malloc'd copy of the unit, "" if none. */
char *lsa_plot_column_unit(const char *column);

/* ---- gp_text.c: writing gnuplot script text ---- */

/* A gnuplot single-quoted string literal of s ('' for a quote). */
void lsa_gp_quote(FILE *f, const char *s);
/* The script preamble: comment lines, `fmt`, `dir` (the script's own
 * directory, from ARG0), `out` (default dir.<stem>.<fmt>), the terminal
 * (pngcairo or svg of width x height pixels), CSV input, num(c) (NaN for an empty cell) and has(c).
 */
void lsa_gp_preamble(FILE *f, const char *stem, const char *what, int width, int height);
/* `name = 'value'  # comment` (comment may be NULL). */
void lsa_gp_string_var(FILE *f, const char *name, const char *value, const char *comment);
/* A display scale for values up to `max_abs` in `unit`: the power of 1000
 * (10^-9 .. 10^6) that brings them into [1, 1000), and its prefix ("m",
 * "µ", ...); writes the prefixed unit ("ms") to `label` (size 16). */
double lsa_gp_scale(double max_abs, const char *unit, char label[16]);

/* ---- run_plot.c: the Fig. 2-style figure of `lamsa run -o DIR` ---- */

/* Writes DIR's plot-run script to `f`; *stem = "plot-run". */
int lsa_plot_run_script(FILE *f, const char *dir, lsa_text *err);

/* ---- json_read.c: a JSON document as a tree ---- */

typedef enum lsa_json_kind {
    LSA_JSON_NULL,
    LSA_JSON_BOOL,
    LSA_JSON_NUMBER,
    LSA_JSON_STRING,
    LSA_JSON_ARRAY,
    LSA_JSON_OBJECT
} lsa_json_kind;

typedef struct lsa_json {
    lsa_json_kind kind;
    double number;          /* NUMBER; BOOL: 0 or 1                        */
    char *string;           /* STRING, UTF-8                               */
    struct lsa_json *items; /* ARRAY: its items; OBJECT: its members' values */
    char **keys;            /* OBJECT: its members' names                  */
    size_t count;
    int line, column; /* where the value starts (1-based)            */
} lsa_json;

/* Parses `text` (len bytes; the file `path` for messages, which name its
 * line and column). */
int lsa_json_parse(lsa_json *v, const char *text, size_t len, const char *path, lsa_text *err);
void lsa_json_free(lsa_json *v);
/* Member `key` of an object (the first of that name), or NULL. */
const lsa_json *lsa_json_member(const lsa_json *v, const char *key);

/* ---- sweep_grid.c: a sweep's grid from its record ---- */

typedef struct lsa_grid_axis {
    char *name;     /* "load.mass"                                       */
    char *column;   /* its CSV column, "load.mass [kg]"                  */
    int logspace;   /* given as {logspace: ...}                          */
    double *values; /* count values in grid order (±inf possible)        */
    size_t count;
} lsa_grid_axis;

typedef struct lsa_grid_coupled {
    char *name;       /* "spring.mass"                                    */
    char *column;     /* "spring.mass [kg]"                               */
    char *expression; /* "load.mass / 500"                                */
} lsa_grid_coupled;

typedef struct lsa_sweep_grid {
    lsa_grid_axis *axes; /* in order: the last varies fastest             */
    size_t naxes;
    lsa_grid_coupled *coupled;
    size_t ncoupled;
    size_t points; /* the product of the axes' counts               */
} lsa_sweep_grid;

/* Reads the "sweep" member of CSV.provenance.json, the record `lamsa sweep
 * -o CSV` writes beside CSV (docs/sweeps.md); a missing record, or one
 * without the member, is bad input. */
int lsa_sweep_grid_read(lsa_sweep_grid *g, const char *csv, lsa_text *err);
void lsa_sweep_grid_free(lsa_sweep_grid *g);

/* ---- sweep_layout.c: the axes a figure of a sweep result draws ---- */

typedef struct lsa_axis {
    long col;       /* column in the table, -1 for none                   */
    double *values; /* its distinct finite values, ascending              */
    size_t count;
    int log; /* log axis (LINES: positive; MAP: log-spaced)        */
} lsa_axis;

typedef enum { LSA_LAYOUT_LINES, LSA_LAYOUT_MAP } lsa_layout_kind;

#define LSA_PLOT_MAX_FAMILY 4 /* other axes of a line plot               */
/* More values than this on a single second axis make a heatmap. */
#define LSA_PLOT_MAX_CURVES 5

typedef struct lsa_sweep_layout {
    lsa_layout_kind kind;
    lsa_axis x;
    lsa_axis y;                       /* MAP: the vertical axis                         */
    long family[LSA_PLOT_MAX_FAMILY]; /* LINES: the other axes' columns (or
                                         coupled columns standing for them) */
    size_t nfamily;
    size_t ncurves;    /* LINES: combinations of the family's values    */
    size_t *curve;     /* LINES: each row's curve, numbered in order of
                          first appearance                               */
    long first_status; /* index of the first "*.status" column           */
} lsa_sweep_layout;

typedef struct lsa_layout_request {
    const char *x, *y, *by; /* axes from --x/--y/--by (a name, "load.mass",
                               or a column, "load.mass [kg]"; or a coupled
                               column's), or NULL                         */
    int linear;             /* --linear                                    */
} lsa_layout_request;

/* The layout of sweep result t over its grid, read from its record
 * (lsa_sweep_grid_read of t->path): the x axis is --x or the axis of the
 * most values; the other axes are --y/--by and the rest with two values
 * or more.  A coupled column may stand for the one axis its value is a
 * strictly monotone function of (on the rows present): the figure is laid
 * out over that axis, at the coupled values.  The table's parameter
 * columns must be the record's and each row's axis values its point's; an
 * infinite value ("inf") may label curves, plot axes need finite ones. */
int lsa_sweep_layout_make(lsa_sweep_layout *l, const lsa_table *t, const lsa_layout_request *req,
                          lsa_text *err);
void lsa_sweep_layout_free(lsa_sweep_layout *l);
/* Index of v among a's values, or -1. */
long lsa_axis_index(const lsa_axis *a, double v);
/* A parameter cell as a number: finite, or ±inf ("inf", "-inf"); -1 if
 * it is neither. */
int lsa_parameter_value(const lsa_table *t, size_t row, size_t col, double *v);

/* ---- sweep_scripts: line plots (line_script.c), maps (map_script.c) ---- */

typedef struct lsa_sweep_plot {
    const lsa_table *table;
    const lsa_sweep_layout *layout;
    const char *csv_name; /* the CSV's file name (the script is beside it) */
    const char *metric;   /* "P_max"                                        */
    int lamsa, direct;    /* systems drawn (a map draws one)               */
    int zone;             /* ratio.<metric>                                */
    int linear;           /* --linear                                      */
    const char *stem;     /* output stem "<base>-<metric>[-zone]"          */
} lsa_sweep_plot;

int lsa_plot_lines_script(FILE *f, const lsa_sweep_plot *p, lsa_text *err);
int lsa_plot_map_script(FILE *f, const lsa_sweep_plot *p, lsa_text *err);

/* ---- contour.c: the ratio = 1 line of a zone map ---- */

/* Marching squares over z (nx * ny, z[i * ny + j] at (x[i], y[j]), NaN
 * missing) for the level z = 0; writes each segment as two "x,y" lines
 * and a blank line, interpolating geometrically along a log axis.
 * Returns the number of segments. */
size_t lsa_contour_zero(FILE *f, const double *x, size_t nx, int xlog, const double *y, size_t ny,
                        int ylog, const double *z);

/* ---- gnuplot.c: running gnuplot, committing the outputs ---- */

/* Writes `script` (len bytes) as DIR/.tmp-STEM.gp, runs gnuplot once per
 * format (png and/or svg) with out = DIR/.tmp-STEM.FMT, and renames every
 * file into place only when all succeeded; otherwise removes them all.
 * Prints the final paths, one a line, on `listing`. */
int lsa_gnuplot_render(const char *dir, const char *stem, const char *script, size_t len, int png,
                       int svg, FILE *listing, lsa_text *err);

#endif
