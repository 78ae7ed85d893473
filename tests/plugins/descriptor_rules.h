/*
 * descriptor_rules.h — the contract a component descriptor built against
 * this <lamsa/plugin.h> must meet, as the plugin tests state it: every rule
 * the host checks when loading (docs/plugin-abi.md §15) and, since a module
 * built against this very header has no excuse for less, exact struct
 * sizes, the current ABI minor, non-empty texts, SI units and only the
 * flag and role bits the header defines.  Plain C, no test framework: a
 * check returns what is wrong, so a test can require it to find a defect.
 */
#ifndef LAMSA_TEST_DESCRIPTOR_RULES_H
#define LAMSA_TEST_DESCRIPTOR_RULES_H

#include <lamsa/plugin.h>

#include <stddef.h>

/* Writes a problem (printf-style) to why[0 .. size-1]; returns 1, "a rule
 * is broken", for `return broken_rule(...)`. */
int broken_rule(char *why, size_t size, const char *format, ...) LAMSA_PRINTF(3, 4);

/* Whether v satisfies p's bounds and flags (the host's check of a value:
 * NaN only for DERIVED, +inf only with INF_OK, exclusive bounds). */
int param_value_allowed(const lamsa_param *p, double v);

/* Whether `unit` is an SI unit expression: "" (none), or factors of
 * 1, m, s, kg, N, J, W, Pa, rad, each with an optional integer power
 * ("^2"), joined by " " (product) or "/" (quotient), e.g. "N s/m". */
int is_si_unit(const char *unit);

/* 0 if descriptor c meets the contract; otherwise 1 with the first broken
 * rule, naming the component (and parameter), written to why[0 .. size-1].
 * Nothing beyond a declared size or count is read. */
int descriptor_problem(const lamsa_component *c, char *why, size_t size);

#endif /* LAMSA_TEST_DESCRIPTOR_RULES_H */
