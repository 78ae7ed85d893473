/* test_reference.c — every LaMSA and direct-actuation row of
 * tests/reference/table-a1.csv (an independent DOP853 implementation of
 * docs/model.md), within 1e-6 relative at rtol 1e-10 and 1e-4 at the
 * default tolerances of docs/model.md §7. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"

#define MAX_COLUMNS 32
#define MAX_ROWS 64

typedef struct table {
    char names[MAX_COLUMNS][32];
    char motor[MAX_ROWS][16];
    double value[MAX_ROWS][MAX_COLUMNS];
    int ncols, nrows;
} table;

static table reference;

static void split_header(char *line)
{
    int c = 0;
    for (char *tok = strtok(line, ",\r\n"); tok && c < MAX_COLUMNS; tok = strtok(NULL, ",\r\n"))
        snprintf(reference.names[c++], sizeof reference.names[0], "%s", tok);
    reference.ncols = c;
}

static void split_row(char *line)
{
    int r = reference.nrows++, c = 0;
    for (char *tok = strtok(line, ",\r\n"); tok && c < MAX_COLUMNS;
         tok = strtok(NULL, ",\r\n"), c++) {
        if (strcmp(reference.names[c], "motor") == 0)
            snprintf(reference.motor[r], sizeof reference.motor[0], "%s", tok);
        reference.value[r][c] = strtod(tok, NULL); /* "inf" parses as ∞ */
    }
}

static int read_reference(void **state)
{
    (void)state;
    FILE *f = fopen(source_path("tests/reference/table-a1.csv"), "r");
    if (!f) return -1;
    char line[4096];
    if (fgets(line, sizeof line, f)) split_header(line);
    while (reference.nrows < MAX_ROWS && fgets(line, sizeof line, f)) split_row(line);
    fclose(f);
    return reference.nrows > 0 ? 0 : -1;
}

static int column(const char *name)
{
    for (int c = 0; c < reference.ncols; c++)
        if (strcmp(reference.names[c], name) == 0) return c;
    fail_msg("reference column %s missing", name);
    return -1;
}

static int metric_named(const char *name)
{
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        if (strcmp(lsa_metric_table[m].name, name) == 0) return m;
    fail_msg("no metric %s", name);
    return -1;
}

static void format_value(char *buf, size_t n, const char *key, double v)
{
    if (isinf(v))
        snprintf(buf, n, "%s=.inf", key);
    else
        snprintf(buf, n, "%s=%.17g", key, v);
}

static void compare(const lsa_result *r, const char *prefix, int row, double rel)
{
    assert_int_equal(r->status, LAMSA_STATUS_OK);
    size_t plen = strlen(prefix);
    for (int c = 0; c < reference.ncols; c++) {
        if (strncmp(reference.names[c], prefix, plen) != 0) continue;
        int m = metric_named(reference.names[c] + plen);
        char what[128];
        snprintf(what, sizeof what, "row %d (%s, m = %g): %s", row + 1, reference.motor[row],
                 reference.value[row][column("load_mass")], reference.names[c]);
        if (!lsa_result_has(r, (lsa_metric)m)) fail_msg("%s not reported", what);
        assert_close(r->value[m], reference.value[row][c], rel, what);
    }
}

static void check_all_rows(const char *rtol, const char *atol, double rel)
{
    for (int row = 0; row < reference.nrows; row++) {
        char mass[64], vmax[64], ract[64];
        format_value(mass, sizeof mass, "load.mass", reference.value[row][column("load_mass")]);
        format_value(vmax, sizeof vmax, "loading_motor.v_max",
                     reference.value[row][column("v_max")]);
        format_value(ract, sizeof ract, "loading_motor.r_act",
                     reference.value[row][column("r_act")]);
        const char *sets[] = {mass, vmax, ract, rtol, atol};
        fixture f;
        fixture_open(&f, "models/cook2022-table-a1.yaml", sets, 5);
        fixture_run(&f);
        compare(&f.lamsa, "lamsa_", row, rel);
        compare(&f.direct, "direct_", row, rel);
        fixture_close(&f);
    }
}

static void table_a1_at_tight_tolerance(void **state)
{
    (void)state;
    check_all_rows("solver.rtol=1e-10", "solver.atol=1e-14", 1e-6);
}

static void table_a1_at_default_tolerance(void **state)
{
    (void)state;
    check_all_rows("solver.rtol=1e-8", "solver.atol=1e-12", 1e-4);
}

/* tests/reference/fig3.csv: P_max against load mass, 1e-5 … 1 kg, for
 * LaMSA and the three direct-actuation motors of Table A1 (light loads
 * leave the latch far up its curve, through the steep form of
 * docs/solver.md). */
static void fig3_power_curves(void **state)
{
    (void)state;
    FILE *f = fopen(source_path("tests/reference/fig3.csv"), "r");
    assert_non_null(f);
    char line[1024];
    assert_non_null(fgets(line, sizeof line, f)); /* header, columns below */
    static const char *const motors[3][3] = {
        {"fv+act", "5", "200"}, {"act_only", ".inf", "200"}, {"fv_only", "5", ".inf"}};
    int rows = 0;
    while (fgets(line, sizeof line, f)) {
        double v[5];
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4]) != 5) continue;
        for (int k = 0; k < 3; k++) {
            char mass[64], vmax[64], ract[64], what[96];
            snprintf(mass, sizeof mass, "load.mass=%.17g", v[0]);
            snprintf(vmax, sizeof vmax, "loading_motor.v_max=%s", motors[k][1]);
            snprintf(ract, sizeof ract, "loading_motor.r_act=%s", motors[k][2]);
            const char *sets[] = {mass, vmax, ract};
            fixture fx;
            fixture_open(&fx, "models/cook2022-table-a1.yaml", sets, 3);
            fixture_run(&fx);
            snprintf(what, sizeof what, "m = %g: LaMSA P_max", v[0]);
            if (k == 0) assert_close(fx.lamsa.value[LSA_P_MAX], v[1], 1e-6, what);
            snprintf(what, sizeof what, "m = %g: direct (%s) P_max", v[0], motors[k][0]);
            assert_close(fx.direct.value[LSA_P_MAX], v[2 + k], 1e-6, what);
            fixture_close(&fx);
        }
        rows++;
    }
    fclose(f);
    assert_true(rows >= 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_a1_at_tight_tolerance),
        cmocka_unit_test(table_a1_at_default_tolerance),
        cmocka_unit_test(fig3_power_curves),
    };
    return cmocka_run_group_tests(tests, read_reference, NULL);
}
