/* vehicle.h -- vehicle.ini schema, loading and validation (internal). */
#ifndef FCSIM_VEHICLE_H
#define FCSIM_VEHICLE_H

#include "converter.h"
#include "engine.h"
#include "fcsim.h"

/* A loaded table file, shared between vehicle clones. */
typedef struct tabfile {
    int refs;
    int kind;   /* an enum pkind: PKIND_TABLE_* */
    char *path; /* as opened */
    union {
        tc_table tc;
        curve fl;
        fuelmap fm;
    } u;
} tabfile;

enum pkind {
    PKIND_REQUIRED,
    PKIND_DEFAULT,
    PKIND_OPTIONAL,
    PKIND_TABLE_CONVERTER,
    PKIND_TABLE_FULLLOAD,
    PKIND_TABLE_FUELMAP
};

#define PTYPE_REQUIRED double
#define PTYPE_DEFAULT double
#define PTYPE_OPTIONAL double
#define PTYPE_TABLE_CONVERTER tabfile *
#define PTYPE_TABLE_FULLLOAD tabfile *
#define PTYPE_TABLE_FUELMAP tabfile *

/* One member per key, named section_key (e.g. p.vehicle_mass_kg). */
typedef struct params {
#define FCSIM_PARAM(sec, key, kind, def, lo, hi, lo_open, hi_open, unit,     \
                    help)                                                     \
    PTYPE_##kind sec##_##key;
#include "params.def"
#undef FCSIM_PARAM
} params;

enum param_id {
#define FCSIM_PARAM(sec, key, kind, def, lo, hi, lo_open, hi_open, unit,     \
                    help)                                                     \
    PID_##sec##_##key,
#include "params.def"
#undef FCSIM_PARAM
    N_PARAMS
};

/* Where a value came from: names[file] (-1: default), line, column. */
typedef struct val_origin {
    int file;
    long line, col;
} val_origin;

struct fcsim_vehicle {
    params p;
    val_origin org[N_PARAMS];
    char **names;          /* ini paths and override texts */
    unsigned char *is_ini; /* names[i] is an ini file */
    size_t nnames;
    const fcsim_memfs *fs; /* NULL: the file system */
};

/* Fill err with a message located at the value of parameter `id`. */
fcsim_status vehicle_err_at(const fcsim_vehicle *v, int id, fcsim_error *err,
                            const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

#endif
