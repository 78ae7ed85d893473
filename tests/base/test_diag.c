/* test_diag.c — collected diagnostics (core/base/diag.h): each message
 * keeps its severity and its text, lsa_diag_append copies both, and a
 * row's reason is the last error's text without its position. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "base/diag.h"

/* A warning whose text reads like an error, errors with and without a
 * position. */
static void report(lsa_diag *d)
{
    lsa_diag_error(d, (lsa_pos){"m.yaml", 3, 4}, "spring: bad");
    lsa_diag_warning(d, (lsa_pos){"m.yaml", 0, 0}, "x: error: quoted");
    lsa_diag_error(d, (lsa_pos){0}, "plain");
    lsa_diag_warning(d, (lsa_pos){"dir/m.yaml", 2, 0}, "error: in the text");
}

static const char *const message[] = {
    "m.yaml:3:4: error: spring: bad",
    "m.yaml: warning: x: error: quoted",
    "error: plain",
    "dir/m.yaml:2: warning: error: in the text",
};
static const char *const text[] = {"spring: bad", "x: error: quoted", "plain",
                                   "error: in the text"};
static const lsa_severity severity[] = {LSA_SEVERITY_ERROR, LSA_SEVERITY_WARNING,
                                        LSA_SEVERITY_ERROR, LSA_SEVERITY_WARNING};

static void assert_reported(const lsa_diag *d, size_t from)
{
    for (size_t i = 0; i < 4; i++) {
        assert_string_equal(d->messages[from + i], message[i]);
        assert_string_equal(lsa_diag_text(d, from + i), text[i]);
        assert_int_equal(d->severity[from + i], severity[i]);
    }
}

static void messages_keep_severity_and_text(void **state)
{
    (void)state;
    lsa_diag d;
    lsa_diag_init(&d);
    report(&d);
    assert_int_equal(d.count, 4);
    assert_int_equal(d.errors, 2);
    assert_reported(&d, 0);
    assert_true(lsa_diag_contains(&d, "quoted"));
    assert_false(lsa_diag_contains(&d, "absent"));
    lsa_diag_free(&d);
    assert_int_equal(d.count, 0);
    lsa_diag_free(&d); /* freeing twice is safe */
}

static void append_copies_severities(void **state)
{
    (void)state;
    lsa_diag src, dst;
    lsa_diag_init(&src);
    lsa_diag_init(&dst);
    report(&src);
    lsa_diag_warning(&dst, (lsa_pos){0}, "first");
    lsa_diag_append(&dst, &src);
    assert_int_equal(dst.count, 5);
    assert_int_equal(dst.errors, 2);
    assert_string_equal(dst.messages[0], "warning: first");
    assert_reported(&dst, 1);
    lsa_diag_append(&dst, &dst); /* onto itself: each message once more */
    assert_int_equal(dst.count, 10);
    assert_int_equal(dst.errors, 4);
    assert_reported(&dst, 6);
    lsa_diag_free(&src);
    assert_string_equal(dst.messages[1], message[0]); /* copies, not borrowed */
    lsa_diag_free(&dst);
}

/* A message dst holds is not added again; the same text as another
 * severity is another message. */
static void append_new_leaves_out_what_is_held(void **state)
{
    (void)state;
    lsa_diag a, b;
    lsa_diag_init(&a);
    lsa_diag_init(&b);
    report(&a);
    report(&b);
    lsa_diag_warning(&b, (lsa_pos){0}, "plain");
    lsa_diag_append_new(&a, &b);
    assert_int_equal(a.count, 5);
    assert_int_equal(a.errors, 2);
    assert_string_equal(a.messages[4], "warning: plain");
    assert_int_equal(a.severity[4], LSA_SEVERITY_WARNING);
    lsa_diag_free(&a);
    lsa_diag_free(&b);
}

/* A row's reason: the last error's text, a later warning aside. */
static void last_error_is_a_rows_reason(void **state)
{
    (void)state;
    lsa_diag d;
    lsa_diag_init(&d);
    assert_null(lsa_diag_last_error(&d));
    lsa_diag_warning(&d, (lsa_pos){"m.yaml", 1, 1}, "only a warning");
    assert_null(lsa_diag_last_error(&d));
    report(&d);
    assert_string_equal(lsa_diag_last_error(&d), "plain");
    lsa_diag_error(&d, (lsa_pos){"m.yaml", 0, 0}, "latch.radius = %g is out of range", -2e-4);
    assert_string_equal(lsa_diag_last_error(&d), "latch.radius = -0.0002 is out of range");
    lsa_diag_free(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(messages_keep_severity_and_text),
        cmocka_unit_test(append_copies_severities),
        cmocka_unit_test(append_new_leaves_out_what_is_held),
        cmocka_unit_test(last_error_is_a_rows_reason),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
