/* test_model_units.c — the loader's small pieces: number spelling and
 * near-miss suggestions. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "model/number.h"
#include "base/suggest.h"

typedef struct spelling {
    const char *text;
    lsa_scalar_kind kind;
    double value; /* for NUMBER */
} spelling;

static const spelling spellings[] = {
    {"20", LSA_SCALAR_NUMBER, 20},
    {"-3", LSA_SCALAR_NUMBER, -3},
    {"+2.5", LSA_SCALAR_NUMBER, 2.5},
    {"0.010", LSA_SCALAR_NUMBER, 0.010},
    {"2.0e-5", LSA_SCALAR_NUMBER, 2.0e-5},
    {"1E3", LSA_SCALAR_NUMBER, 1000},
    {"1e+3", LSA_SCALAR_NUMBER, 1000},
    {".5", LSA_SCALAR_NUMBER, 0.5},
    {"5.", LSA_SCALAR_NUMBER, 5},
    {"1e-400", LSA_SCALAR_NUMBER, 0}, /* underflow: a tiny number */
    {"1e999", LSA_SCALAR_OVERFLOW, 0},
    {"-1e999", LSA_SCALAR_OVERFLOW, 0},
    {".inf", LSA_SCALAR_INF, 0},
    {".Inf", LSA_SCALAR_INF, 0},
    {".INF", LSA_SCALAR_INF, 0},
    {"+.inf", LSA_SCALAR_INF, 0},
    {"-.inf", LSA_SCALAR_NEG_INF, 0},
    {"-.Inf", LSA_SCALAR_NEG_INF, 0},
    {".nan", LSA_SCALAR_NAN, 0},
    {".NaN", LSA_SCALAR_NAN, 0},
    {".NAN", LSA_SCALAR_NAN, 0},
    {"true", LSA_SCALAR_TRUE, 0},
    {"True", LSA_SCALAR_TRUE, 0},
    {"TRUE", LSA_SCALAR_TRUE, 0},
    {"false", LSA_SCALAR_FALSE, 0},
    {"FALSE", LSA_SCALAR_FALSE, 0},
    {"", LSA_SCALAR_NULL, 0},
    {"~", LSA_SCALAR_NULL, 0},
    {"null", LSA_SCALAR_NULL, 0},
    {"NULL", LSA_SCALAR_NULL, 0},
    /* strtod would take these; YAML does not spell numbers so. */
    {"inf", LSA_SCALAR_OTHER, 0},
    {"infinity", LSA_SCALAR_OTHER, 0},
    {"nan", LSA_SCALAR_OTHER, 0},
    {"0x10", LSA_SCALAR_OTHER, 0},
    {"0x1p3", LSA_SCALAR_OTHER, 0},
    {" 1", LSA_SCALAR_OTHER, 0},
    {"1 ", LSA_SCALAR_OTHER, 0},
    {"20 N", LSA_SCALAR_OTHER, 0},
    {"1_000", LSA_SCALAR_OTHER, 0},
    {"1e", LSA_SCALAR_OTHER, 0},
    {".", LSA_SCALAR_OTHER, 0},
    {"+", LSA_SCALAR_OTHER, 0},
    {"--1", LSA_SCALAR_OTHER, 0},
    {"..inf", LSA_SCALAR_OTHER, 0},
    {"+-.inf", LSA_SCALAR_OTHER, 0},
    {"yes", LSA_SCALAR_OTHER, 0},
    {"tRUE", LSA_SCALAR_OTHER, 0},
};

static void test_spellings(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof spellings / sizeof spellings[0]; i++) {
        double v = -1;
        lsa_scalar_kind kind = lsa_scalar_classify(spellings[i].text, &v);
        if (kind != spellings[i].kind)
            fail_msg("'%s': kind %d, want %d", spellings[i].text, kind, spellings[i].kind);
        if (kind == LSA_SCALAR_NUMBER && v != spellings[i].value &&
            !(spellings[i].value == 0 && fabs(v) < 1e-300))
            fail_msg("'%s': %g, want %g", spellings[i].text, v, spellings[i].value);
    }
}

static void test_special_values(void **state)
{
    (void)state;
    double v;
    assert_int_equal(lsa_scalar_classify(".inf", &v), LSA_SCALAR_INF);
    assert_true(isinf(v) && v > 0);
    assert_int_equal(lsa_scalar_classify("-.inf", &v), LSA_SCALAR_NEG_INF);
    assert_true(isinf(v) && v < 0);
    assert_int_equal(lsa_scalar_classify(".nan", &v), LSA_SCALAR_NAN);
    assert_true(isnan(v));
    assert_int_equal(lsa_scalar_classify("true", &v), LSA_SCALAR_TRUE);
    assert_true(v == 1.0);
    assert_int_equal(lsa_scalar_classify("false", &v), LSA_SCALAR_FALSE);
    assert_true(v == 0.0);
}

static void test_number_prefix(void **state)
{
    (void)state;
    assert_int_equal(lsa_number_prefix("20 N"), 2);
    assert_int_equal(lsa_number_prefix("2.0e-5kg"), 6);
    assert_int_equal(lsa_number_prefix("1e"), 1);
    assert_int_equal(lsa_number_prefix("N"), 0);
    assert_int_equal(lsa_number_prefix("-.5"), 3);
    assert_int_equal(lsa_number_prefix("-."), 0);
}

static void test_edit_distance(void **state)
{
    (void)state;
    assert_int_equal(lsa_edit_distance("radius", "radius"), 0);
    assert_int_equal(lsa_edit_distance("radus", "radius"), 1);
    assert_int_equal(lsa_edit_distance("raidus", "radius"), 1); /* swap */
    assert_int_equal(lsa_edit_distance("F_MAX", "F_max"), 0);   /* case */
    assert_int_equal(lsa_edit_distance("", "abc"), 3);
    assert_int_equal(lsa_edit_distance("rädus", "radius"), 2); /* UTF-8 */
    assert_int_equal(lsa_edit_distance("kitten", "sitting"), 3);
    char long_word[100];
    memset(long_word, 'a', sizeof long_word - 1);
    long_word[sizeof long_word - 1] = '\0';
    assert_true(lsa_edit_distance(long_word, "a") > 2);
}

static void test_suggest(void **state)
{
    (void)state;
    lsa_names names;
    lsa_names_init(&names);
    const char *const params[] = {"plugin", "mass", "mu", "v0", "radius", "F_max"};
    for (size_t i = 0; i < sizeof params / sizeof params[0]; i++) lsa_names_add(&names, params[i]);
    assert_string_equal(lsa_suggest("radus", &names), "radius");
    assert_string_equal(lsa_suggest("f_max", &names), "F_max");
    assert_string_equal(lsa_suggest("MASS", &names), "mass");
    assert_string_equal(lsa_suggest("pluginn", &names), "plugin");
    assert_string_equal(lsa_suggest("nu", &names), "mu");
    assert_null(lsa_suggest("x", &names)); /* 2 edits from "mu": too short */
    assert_null(lsa_suggest("colour", &names));

    lsa_text t;
    lsa_text_init(&t);
    lsa_text_suggestion(&t, "colour", &names, "parameters");
    assert_string_equal(lsa_text_str(&t), "; valid parameters: plugin, mass, "
                                          "mu, v0, radius, F_max");
    lsa_text_init(&t);
    lsa_text_suggestion(&t, "radus", &names, "parameters");
    assert_string_equal(lsa_text_str(&t), "; did you mean 'radius'?");
    lsa_names_free(&names);
}

static void test_text_bounds(void **state)
{
    (void)state;
    lsa_text t;
    lsa_text_init(&t);
    for (int i = 0; i < 2000; i++) lsa_text_addf(&t, "x");
    assert_int_equal(strlen(lsa_text_str(&t)), LSA_TEXT_CAPACITY - 1);
    assert_string_equal(lsa_text_str(&t) + LSA_TEXT_CAPACITY - 4, "...");
    lsa_text_init(&t);
    lsa_text_quote(&t, "a\nb", 3);
    assert_string_equal(lsa_text_str(&t), "'a\\nb'");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spellings),     cmocka_unit_test(test_special_values),
        cmocka_unit_test(test_number_prefix), cmocka_unit_test(test_edit_distance),
        cmocka_unit_test(test_suggest),       cmocka_unit_test(test_text_bounds),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
