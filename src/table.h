/* table.h -- 1-D and 2-D lookup tables (internal).
 *
 * Axes are strictly increasing and values finite (checked by the loaders).
 * Edge policy: linear/bilinear interpolation inside, the edge value
 * outside (clamping).  Lookups take a cache (the last interval found):
 * when successive queries move little, as in a drive cycle, the interval
 * is found in O(1); otherwise by binary search. */
#ifndef FCSIM_TABLE_H
#define FCSIM_TABLE_H

#include <stddef.h>

/* Index i in [0, n-2] with x[i] <= v < x[i+1]; 0 below x[0] and n-2 at or
 * above x[n-1].  n >= 2.  Plain binary search. */
size_t table_bsearch(const double *x, size_t n, double v);

/* The same, starting from *cache (updated; any value is accepted). */
size_t table_find(const double *x, size_t n, double v, size_t *cache);

/* Piecewise-linear curve y(x), clamped outside [x[0], x[n-1]]. */
typedef struct curve {
    size_t n;
    double *x;
    double *y;
    double *ix;   /* 1/(x[i+1] - x[i]), or NULL (then divided per lookup) */
} curve;

double curve_eval(const curve *c, double x, size_t *cache);

/* Bilinear grid z(x, y) over nx*ny nodes, z[i*ny + j] at (x[i], y[j]),
 * clamped outside the grid. */
typedef struct grid {
    size_t nx, ny;
    double *x;
    double *y;
    double *z;
    double *ix, *iy; /* inverse cell widths, or NULL */
} grid;

/* Inverse interval widths of x[0..n) in a new array; NULL = no memory. */
double *table_inverse_widths(const double *x, size_t n);

double grid_eval(const grid *g, double x, double y, size_t *cx, size_t *cy);

#endif
