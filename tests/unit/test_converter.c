/* test_converter.c -- closed-form converter solution. */
#include <string.h>

#include "check.h"
#include "model/converter.h"

static const char linear_tc[] = "speed_ratio,torque_ratio,mp1000_nm\n"
                                "0,2,40\n1,1,0\n";
static const char shaped_tc[] =
    "# like the reference converter, with an overrun part\n"
    "speed_ratio,torque_ratio,mp1000_nm\n"
    "0.000,2.8700,37.500\n0.100,2.5931,37.500\n0.200,2.3241,37.125\n"
    "0.300,2.0639,36.375\n0.400,1.8140,35.625\n0.500,1.5763,34.500\n"
    "0.600,1.3543,32.625\n0.700,1.1542,30.000\n0.750,1.0671,28.125\n"
    "0.800,1.0000,25.500\n0.850,1.0000,22.500\n0.900,1.0000,18.750\n"
    "0.950,1.0000,10.500\n1.000,1.0000,0.000\n1.100,1.0000,-4.004\n"
    "2.000,1.0000,-40.0\n";

static int load(const char *text, tc_table *tc, fcsim_error *err)
{
    fcsim_memfile f = {"tc.csv", text, strlen(text)};
    fcsim_memfs fs = {&f, 1};
    return tc_load("tc.csv", &fs, tc, err) == FCSIM_OK;
}

/* mu and mp at nu by linear interpolation of the table (the forward
 * model the solver inverts). */
static void forward(const tc_table *tc, double nu, double *mu, double *mp)
{
    size_t j = 0;
    double t;
    while (j + 2 < tc->n && nu > tc->nu[j + 1])
        j++;
    t = (nu - tc->nu[j]) / (tc->nu[j + 1] - tc->nu[j]);
    *mu = tc->mu[j] + t * (tc->mu[j + 1] - tc->mu[j]);
    *mp = tc->mp[j] + t * (tc->mp[j + 1] - tc->mp[j]);
}

TEST(converter_hand_point)
{
    tc_table tc;
    fcsim_error err;
    tc_point p;
    size_t cache = 0;
    CHECK(load(linear_tc, &tc, &err));
    /* nu = 0.5: mu = 1.5, mp = 20, g = 120 -> T_t = 120 Nm at 1000 rpm */
    tc_solve(&tc, 1000, 120, &cache, &p);
    CHECK_REL(p.nu, 0.5, 1e-12);
    CHECK_REL(p.mu, 1.5, 1e-12);
    CHECK_REL(p.n_pump, 2000, 1e-12);
    CHECK_REL(p.t_pump, 80, 1e-12);
    tc_free(&tc);
}

TEST(converter_solve_recovers_speed_ratio)
{
    tc_table tc;
    fcsim_error err;
    size_t cache = 0;
    int k;
    CHECK(load(shaped_tc, &tc, &err));
    CHECK(tc.nseg == 13); /* coupling point at nu = 1 */
    for (k = 1; k < 1000; k++) {
        double nu = k / 1000.0, mu, mp, n_p, n_t, t_p;
        tc_point p;
        forward(&tc, nu, &mu, &mp);
        n_p = 800 + 1.7 * k; /* pump speed */
        n_t = nu * n_p;
        t_p = mp * (n_p / 1000) * (n_p / 1000);
        tc_solve(&tc, n_t, mu * t_p, &cache, &p);
        CHECK_REL_FLOOR(p.nu, nu, 1e-9, 1e-3);
        CHECK_REL(p.n_pump, n_p, 1e-9);
        CHECK_REL(p.t_pump, t_p, 1e-9);
        CHECK_REL(p.mu, mu, 1e-9);
    }
    tc_free(&tc);
}

TEST(converter_extreme_loads_stay_finite)
{
    tc_table tc;
    fcsim_error err;
    size_t cache = 0;
    tc_point p;
    CHECK(load(shaped_tc, &tc, &err));
    /* turbine almost still: tends to stall, n_p = 1000*sqrt(T/(mu0 mp0)) */
    tc_solve(&tc, 1e-200, 107.625, &cache, &p);
    CHECK_REL(p.n_pump, 1000, 1e-9);
    CHECK(p.nu >= 0 && p.nu < 1e-100);
    /* tiny load at high speed: close to the coupling point */
    tc_solve(&tc, 3000, 1e-9, &cache, &p);
    CHECK(p.nu > 0.999 && p.nu <= 1);
    CHECK(p.n_pump >= 3000 && p.n_pump < 3001);
    tc_free(&tc);
}

TEST(converter_held_creep_stall_overrun)
{
    tc_table tc;
    fcsim_error err;
    size_t cache = 0;
    tc_point p;
    CHECK(load(linear_tc, &tc, &err));
    /* stall at idle 800: T_p = 40 * 0.64 = 25.6 Nm, turbine 2*25.6 */
    tc_held(&tc, 0, 800, &cache, &p);
    CHECK_REL(p.t_pump, 25.6, 1e-12);
    CHECK_REL(p.mu * p.t_pump, 51.2, 1e-12);
    /* creep: nu' = 200/800 = 0.25 -> mp = 30, mu = 1.75 */
    tc_held(&tc, 200, 800, &cache, &p);
    CHECK_REL(p.nu, 0.25, 1e-15);
    CHECK_REL(p.t_pump, 19.2, 1e-12);
    CHECK_REL(p.mu, 1.75, 1e-12);
    tc_free(&tc);
    CHECK(load(shaped_tc, &tc, &err));
    /* overrun: nu' = 1.1 -> mp = -4.004: the turbine drives the pump */
    tc_held(&tc, 880, 800, &cache, &p);
    CHECK_REL(p.t_pump, -4.004 * 0.64, 1e-12);
    /* beyond the table: clamped at its last row */
    tc_held(&tc, 8000, 800, &cache, &p);
    CHECK_REL(p.t_pump, -40.0 * 0.64, 1e-12);
    tc_free(&tc);
}

/* Turbine against the pump (nu < 0): the stall row extended, or the
 * table's rows below 0; the traction part is unchanged by them. */
TEST(converter_held_reversal)
{
    static const char rev_tc[] = "speed_ratio,torque_ratio,mp1000_nm\n"
                                 "-1,3,60\n0,2,40\n1,1,0\n";
    tc_table tc;
    fcsim_error err;
    size_t cache = 0;
    tc_point p;
    CHECK(load(linear_tc, &tc, &err));
    CHECK(tc.nrev == 0);
    /* nu = -600/800 = -0.75: stall row, T_p = 40 * 0.64, mu = 2 */
    tc_held(&tc, -600, 800, &cache, &p);
    CHECK_REL(p.nu, -0.75, 1e-15);
    CHECK_REL(p.t_pump, 25.6, 1e-12);
    CHECK_REL(p.mu, 2, 1e-15);
    tc_free(&tc);
    CHECK(load(rev_tc, &tc, &err));
    CHECK(tc.nrev == 2 && tc.n == 2 && tc.nu[0] == 0 && tc.mp[0] == 40);
    /* -0.75 is a quarter of the way from -1 to 0: mu = 2.75, mp = 55 */
    tc_held(&tc, -600, 800, &cache, &p);
    CHECK_REL(p.mu, 2.75, 1e-12);
    CHECK_REL(p.t_pump, 55 * 0.64, 1e-12);
    /* below the lowest row: clamped there */
    tc_held(&tc, -1600, 800, &cache, &p);
    CHECK_REL(p.t_pump, 60 * 0.64, 1e-12);
    /* traction still from 0: nu = 0.5 carries 120 Nm at 1000 rpm */
    tc_solve(&tc, 1000, 120, &cache, &p);
    CHECK_REL(p.nu, 0.5, 1e-12);
    CHECK_REL(p.n_pump, 2000, 1e-12);
    tc_held(&tc, 200, 800, &cache, &p);
    CHECK_REL(p.t_pump, 19.2, 1e-12);
    tc_free(&tc);
}

TEST(converter_table_validation)
{
    tc_table tc;
    fcsim_error err;
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n0.1,2,40\n1,1,0\n", &tc,
                &err));
    CHECK_HAS(err.text, "tc.csv:2:1: the table needs a row at speed_ratio 0");
    /* rows below 0 are allowed, but a row at 0 is still required */
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n-0.5,2,40\n0.1,2,40\n"
                "1,1,0\n",
                &tc, &err));
    CHECK_HAS(err.text, "tc.csv:3:1: the table needs a row at speed_ratio 0");
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n-1,3,0\n0,2,40\n1,1,0\n",
                &tc, &err));
    CHECK_HAS(err.text, "tc.csv:2:6: mp1000_nm below speed ratio 0 must be "
                        "positive");
    /* mp falling from 100 to 10 over -0.5..0: 2*100 > -0.5*(-180) holds,
     * 2*10 > 0 holds; from 100 at -1 to 10 at -0.9: 2*100 > -1*(-900) fails */
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n-1,3,100\n-0.9,3,10\n"
                "0,2,40\n1,1,0\n",
                &tc, &err));
    CHECK_HAS(err.text, "tc.csv:3: mp1000_nm falls so steeply between "
                        "speed ratios -1 and -0.9");
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n0,2,0\n1,1,0\n", &tc,
                &err));
    CHECK_HAS(err.text, "mp1000_nm at stall must be positive");
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n0,2,40\n0.9,1,10\n", &tc,
                &err));
    CHECK_HAS(err.text, "never reaches 0");
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n0,2,40\n0.5,1.5,30\n"
                "0.5,1,0\n",
                &tc, &err));
    CHECK_HAS(err.text, "tc.csv:4:1: speed_ratio must increase strictly");
    /* capacity rising so fast that mu*mp/nu^2 rises on 0.5..0.6 */
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n0,2,40\n0.5,1.5,10\n"
                "0.6,1.4,100\n1,1,0\n",
                &tc, &err));
    CHECK_HAS(err.text, "must fall as the speed ratio rises, but it does not "
                        "between speed ratios 0.5 and 0.6");
    CHECK(!load("speed_ratio,torque_ratio,mp1000_nm\n0,0,40\n1,1,0\n", &tc,
                &err));
    CHECK_HAS(err.text, "tc.csv:2:3: torque_ratio must be at least 0.01");
}

/* tc_solve_batch gives tc_solve's points bit for bit, in any mix of
 * segments and loads (the shaped table, 64 points from creep to the
 * coupling point and from 50 to 3000 turbine rpm). */
TEST(converter_batch_equals_single)
{
    tc_table tc;
    fcsim_error err;
    double n_t[TC_BATCH], t_t[TC_BATCH];
    tc_point one, batch[TC_BATCH];
    size_t i, c1 = 0, c2 = 0;
    CHECK(load(shaped_tc, &tc, &err));
    for (i = 0; i < TC_BATCH; i++) {
        n_t[i] = 50 + 3000.0 * (double)((i * 37) % TC_BATCH) / TC_BATCH;
        t_t[i] = 0.5 + 400.0 * (double)((i * 11) % TC_BATCH) / TC_BATCH;
    }
    tc_solve_batch(&tc, TC_BATCH, n_t, t_t, &c1, batch);
    for (i = 0; i < TC_BATCH; i++) {
        tc_solve(&tc, n_t[i], t_t[i], &c2, &one);
        CHECK(memcmp(&one, &batch[i], sizeof one) == 0);
        CHECK(batch[i].nu > 0 && batch[i].nu <= 1);
    }
    tc_free(&tc);
}

