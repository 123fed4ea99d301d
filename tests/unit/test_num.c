/* test_num.c -- strict number parsing and exact formatting. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "num.h"

static num_result parse(const char *s, double *x)
{
    return num_parse(s, strlen(s), x);
}

TEST(num_parse_accepts_decimals)
{
    double x = 0;
    CHECK(parse("42", &x) == NUM_OK && x == 42);
    CHECK(parse("-0.5", &x) == NUM_OK && x == -0.5);
    CHECK(parse("+.25", &x) == NUM_OK && x == 0.25);
    CHECK(parse("3.", &x) == NUM_OK && x == 3);
    CHECK(parse("1e-3", &x) == NUM_OK && x == 1e-3);
    CHECK(parse("  7.5\t", &x) == NUM_OK && x == 7.5);
    CHECK(parse("2.5E+2", &x) == NUM_OK && x == 250);
}

TEST(num_parse_refuses_everything_else)
{
    double x = 99;
    CHECK(parse("", &x) == NUM_EMPTY);
    CHECK(parse("   ", &x) == NUM_EMPTY);
    CHECK(parse("abc", &x) == NUM_SYNTAX);
    CHECK(parse("1.2.3", &x) == NUM_SYNTAX);
    CHECK(parse("12kg", &x) == NUM_SYNTAX);
    CHECK(parse("1,5", &x) == NUM_SYNTAX);
    CHECK(parse("0x10", &x) == NUM_SYNTAX);
    CHECK(parse("1e", &x) == NUM_SYNTAX);
    CHECK(parse(".", &x) == NUM_SYNTAX);
    CHECK(parse("- 1", &x) == NUM_SYNTAX);
    CHECK(parse("nan", &x) == NUM_NONFINITE);
    CHECK(parse("-inf", &x) == NUM_NONFINITE);
    CHECK(parse("Infinity", &x) == NUM_NONFINITE);
    CHECK(parse("1e999", &x) == NUM_NONFINITE);
    CHECK(x == 99); /* untouched on failure */
}

TEST(num_shortest_round_trips)
{
    char buf[64];
    unsigned long seed = 12345;
    int i;
    num_shortest(buf, sizeof buf, 0.1);
    CHECK_STR(buf, "0.1");
    num_shortest(buf, sizeof buf, 10);
    CHECK_STR(buf, "10");
    num_shortest(buf, sizeof buf, 1500);
    CHECK_STR(buf, "1500");
    num_shortest(buf, sizeof buf, -0.0);
    CHECK_STR(buf, "0");
    num_shortest(buf, sizeof buf, 1e-7);
    CHECK_STR(buf, "1e-07");
    num_shortest(buf, sizeof buf, 1.0 / 3);
    CHECK_STR(buf, "0.3333333333333333");
    num_shortest(buf, sizeof buf, 0.0 / 0.0 * 0);
    CHECK_STR(buf, "null");
    for (i = 0; i < 20000; i++) {
        double x;
        seed = seed * 6364136223846793005UL + 1442695040888963407UL;
        x = (double)(seed >> 11) / 9007199254740992.0; /* [0, 1) */
        x = (x - 0.5) * pow(10, (double)(i % 40) - 20);
        num_shortest(buf, sizeof buf, x);
        CHECK(strtod(buf, NULL) == x);
    }
}

TEST(num_fixed_matches_printf_without_negative_zero)
{
    char buf[NUM_FIXED_MAX + 1];
    size_t n;
    n = num_fixed(buf, 3.14159, 3);
    buf[n] = '\0';
    CHECK_STR(buf, "3.142");
    n = num_fixed(buf, -0.0004, 3);
    buf[n] = '\0';
    CHECK_STR(buf, "0.000");
    n = num_fixed(buf, -0.0, 2);
    buf[n] = '\0';
    CHECK_STR(buf, "0.00");
    n = num_fixed(buf, -2.5, 0);
    buf[n] = '\0';
    CHECK_STR(buf, "-2");
    n = num_fixed(buf, 1e300, 4);
    buf[n] = '\0';
    CHECK(n <= NUM_FIXED_MAX && strchr(buf, 'e') != NULL);
}
