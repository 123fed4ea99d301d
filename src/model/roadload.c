/* roadload.c -- the article's resistance equation (section 2.7), with
 * the rolling law's speed coefficient k_v a key (article: 1/1500).
 * roadload_eval is inline in roadload.h (the interval loop calls it once
 * an interval); this unit keeps the layer's object. */
#include "model/roadload.h"

typedef int roadload_unit_not_empty; /* ISO C: a translation unit declares */
