/* fuzz_ref.c -- the reference truck and short cycles for the harnesses. */
#include "fuzz_ref.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "ref_truck.h"

static const char conv_linear[] = "speed_ratio,torque_ratio,mp1000_nm\n"
                                  "0,2,40\n"
                                  "1,1,0\n";
static const char fl_flat[] = "speed_rpm,torque_nm\n"
                              "500,300\n"
                              "3000,300\n";
static const char fm_bilinear[] = "speed_rpm,torque_nm,fuel_g_per_h\n"
                                  "1000,0,400\n"
                                  "1000,200,4400\n"
                                  "3000,0,800\n"
                                  "3000,200,4800\n";
static const char fm_bsfc[] = "speed_rpm,torque_nm,bsfc_g_per_kwh\n"
                              "800,20,300\n"
                              "800,170,230\n"
                              "2400,20,320\n"
                              "2400,170,240\n";
static const char cycle_mixed[] = "time_s,speed_kmh,gear,grade_pct,lift_mps,steer\n"
                                  "0,0,N,0,0,0\n"
                                  "1,0,F,0,0,0\n"
                                  "2,0,N,0,0.4,0\n"
                                  "3,0,N,0,0.4,0\n"
                                  "4,0,N,0,-0.45,0\n"
                                  "5,2,R,0,0,1\n"
                                  "6,4,R,0,0,1\n"
                                  "7,1,R,0,0,1\n"
                                  "8,0,N,0,0,0\n"
                                  "9,3,F,0,0,0.2\n"
                                  "10,8,F,3,0,0.2\n"
                                  "11,12,F,3,0,0\n"
                                  "12,12,F,-4,0,0\n"
                                  "13,6,F,0,0,0\n"
                                  "14,6,N,0,0,0\n"
                                  "15,1,F,0,0,0\n"
                                  "16,0.5,F,0,0,0\n"
                                  "17,0,F,0,0,0\n";
static const char cycle_hyd[] = "time_s,speed_kmh,gear,grade_pct,hyd_kw,lift_mps\n"
                                "0,0,N,0,0,0\n"
                                "0.5,0,N,0,12.5,0.4\n"
                                "1,3,F,10,3,0\n"
                                "2,9,F,10,0,0\n"
                                "3,9,F,-10,1,0\n"
                                "4,4,R,0,0,0\n"
                                "5,0,,0,20,0.2\n";

static const fcsim_memfile files[] = {
    {"vehicle.ini", ref_vehicle_ini, sizeof ref_vehicle_ini - 1},
    {"converter.csv", ref_converter_csv, sizeof ref_converter_csv - 1},
    {"full_load.csv", ref_full_load_csv, sizeof ref_full_load_csv - 1},
    {"fuel_map.csv", ref_fuel_map_csv, sizeof ref_fuel_map_csv - 1},
    {"conv_linear.csv", conv_linear, sizeof conv_linear - 1},
    {"fl_flat.csv", fl_flat, sizeof fl_flat - 1},
    {"fm_bilinear.csv", fm_bilinear, sizeof fm_bilinear - 1},
    {"fm_bsfc.csv", fm_bsfc, sizeof fm_bsfc - 1}};
static const fcsim_memfs fs = {files, sizeof files / sizeof files[0]};

static fcsim_vehicle *vehicle;
static fcsim_cycle *cycles[FUZZ_REF_CYCLES];
static fuzz_text lap;

int fuzz_text_emit(void *user, const char *text, size_t len)
{
    fuzz_text *t = user;
    if (t->len + len > t->cap)
        return 1;
    if (!t->buf) {
        t->buf = malloc(t->cap);
        if (!t->buf)
            abort();
    }
    memcpy(t->buf + t->len, text, len);
    t->len += len;
    return 0;
}

static void load_cycle(int i, const char *data, size_t len)
{
    fcsim_error err;
    fcsim_status st = fcsim_cycle_load_buffer(data, len, "ref-cycle",
                                              &cycles[i], &err);
    if (st != FCSIM_OK) {
        fprintf(stderr, "fuzz_ref: cycle %d: %s\n", i, err.text);
        abort();
    }
}

static void init(void)
{
    fcsim_error err;
    fcsim_vdi2198 *gen;
    if (vehicle)
        return;
    if (fcsim_vehicle_load_memfs("vehicle.ini", &fs, &vehicle, &err) !=
        FCSIM_OK) {
        fprintf(stderr, "fuzz_ref: %s\n", err.text);
        abort();
    }
    FUZZ_CHECK(fcsim_vdi2198_new(&gen) == FCSIM_OK);
    FUZZ_CHECK(fcsim_vdi2198_set(gen, "duration-s", "60", &err) == FCSIM_OK);
    lap.cap = 1 << 20;
    FUZZ_CHECK(fcsim_vdi2198_write(gen, fuzz_text_emit, &lap, &err) ==
               FCSIM_OK);
    fcsim_vdi2198_free(gen);
    load_cycle(0, lap.buf, lap.len);
    load_cycle(1, cycle_mixed, sizeof cycle_mixed - 1);
    load_cycle(2, cycle_hyd, sizeof cycle_hyd - 1);
}

const fcsim_vehicle *fuzz_ref_vehicle(void)
{
    init();
    return vehicle;
}

const fcsim_cycle *fuzz_ref_cycle(int i)
{
    init();
    return i >= 0 && i < FUZZ_REF_CYCLES ? cycles[i] : NULL;
}
