/* fuzz_ref.h -- a valid vehicle and cycles for the fuzz targets that
 * change or drive them (set, vdi2198).  Built once per process. */
#ifndef FCSIM_FUZZ_REF_H
#define FCSIM_FUZZ_REF_H

#include "fcsim.h"

/* The reference truck, loaded from an in-memory copy of
 * data/tmsn-alf-3500 (files vehicle.ini, converter.csv, full_load.csv,
 * fuel_map.csv) that also holds the alternative tables conv_linear.csv,
 * fl_flat.csv, fm_bilinear.csv and fm_bsfc.csv. */
const fcsim_vehicle *fuzz_ref_vehicle(void);

/* Short cycles: 0 = one VDI 2198 lap (60 s, from the generator),
 * 1 = every mode (tests/fixtures/mixed.csv), 2 = measured hyd_kw with
 * grades. */
#define FUZZ_REF_CYCLES 3
const fcsim_cycle *fuzz_ref_cycle(int i);

/* Growing text buffer for fcsim_vdi2198_write; emit stops past `cap`. */
typedef struct fuzz_text {
    char *buf;
    size_t len, cap;
} fuzz_text;
int fuzz_text_emit(void *user, const char *text, size_t len);

#endif
