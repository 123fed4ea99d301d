/* table.c -- interpolation with cached-interval search. */
#include "table.h"

size_t table_bsearch(const double *x, size_t n, double v)
{
    size_t lo = 0, hi = n - 1; /* invariant: answer in [lo, hi) */
    if (!(v >= x[0]))
        return 0;
    if (v >= x[n - 1])
        return n - 2;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (v < x[mid])
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

size_t table_find(const double *x, size_t n, double v, size_t *cache)
{
    size_t i = *cache;
    if (i > n - 2)
        i = n - 2;
    if (v >= x[i]) {
        if (i == n - 2 || v < x[i + 1])
            return *cache = i;
        if (i + 1 == n - 2 || v < x[i + 2])
            return *cache = i + 1;
    } else if (i > 0 && v >= x[i - 1]) {
        return *cache = i - 1;
    } else if (i == 0) {
        return *cache = 0;
    }
    return *cache = table_bsearch(x, n, v);
}

#include <stdlib.h>

double *table_inverse_widths(const double *x, size_t n)
{
    double *w = malloc((n > 1 ? n - 1 : 1) * sizeof *w);
    size_t i;
    for (i = 0; w && i + 1 < n; i++)
        w[i] = 1 / (x[i + 1] - x[i]);
    return w;
}

/* Interpolation weight of v in interval i of x, clamped to [0, 1]. */
static double weight(double v, const double *x, const double *inv, size_t i)
{
    double t = inv ? (v - x[i]) * inv[i] : (v - x[i]) / (x[i + 1] - x[i]);
    return t < 0 ? 0 : (t > 1 ? 1 : t);
}

double curve_eval(const curve *c, double x, size_t *cache)
{
    size_t i = table_find(c->x, c->n, x, cache);
    double t = weight(x, c->x, c->ix, i);
    return c->y[i] + t * (c->y[i + 1] - c->y[i]);
}

double grid_eval(const grid *g, double x, double y, size_t *cx, size_t *cy)
{
    size_t i = table_find(g->x, g->nx, x, cx);
    size_t j = table_find(g->y, g->ny, y, cy);
    double tx = weight(x, g->x, g->ix, i);
    double ty = weight(y, g->y, g->iy, j);
    const double *r0 = g->z + i * g->ny + j;
    const double *r1 = r0 + g->ny;
    double a = r0[0] + ty * (r0[1] - r0[0]);
    double b = r1[0] + ty * (r1[1] - r1[0]);
    return a + tx * (b - a);
}
