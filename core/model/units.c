/* units.c — values with units through UDUNITS-2; see units.h. */
#include "units.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <udunits2.h>

const char lsa_unit_any[] = "";

/* Longest unit definition read back (UT_DEFINITION), in bytes. */
#define DEFINITION_MAX 512

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static ut_system *units_system; /* under `lock`; NULL until first needed */
static int units_system_failed; /* the database could not be read        */

/* The process's unit system, read on first use; call under `lock`. */
static ut_system *system_get(void)
{
    if (!units_system && !units_system_failed) {
        units_system = ut_read_xml(NULL);
        units_system_failed = units_system == NULL;
    }
    return units_system;
}

__attribute__((destructor)) static void system_release(void)
{
    pthread_mutex_lock(&lock);
    ut_free_system(units_system);
    units_system = NULL;
    pthread_mutex_unlock(&lock);
}

static ut_unit *parse(ut_system *s, const char *spelling)
{
    if (!spelling[0]) return ut_get_dimensionless_unit_one(s);
    return ut_parse(s, spelling, UT_UTF8);
}

/* Frees a unit parse() returned (the dimensionless one is the system's). */
static void release(ut_system *s, ut_unit *u)
{
    if (u && u != ut_get_dimensionless_unit_one(s)) ut_free(u);
}

/* The SI unit of u's dimension: its definition in base units ("0.001 kg",
 * "K @ 273.15", "0.01 1") without the scale factor and the offset. */
static ut_unit *si_unit_of(ut_system *s, const ut_unit *u)
{
    char definition[DEFINITION_MAX];
    int n = ut_format(u, definition, sizeof definition, UT_DEFINITION | UT_ASCII);
    if (n < 0 || (size_t)n >= sizeof definition) return NULL;
    char *offset = strstr(definition, " @ ");
    if (offset) *offset = '\0';
    char *end;
    (void)strtod(definition, &end);
    const char *base = definition;
    if (end != definition && *end == '\0')
        base = ""; /* a bare scale: dimensionless */
    else if (end != definition && *end == ' ')
        base = end + 1;
    if (strcmp(base, "1") == 0) base = "";
    return parse(s, base);
}

/* Does the written unit start with a number (other than "1/") or shift
 * its origin ("@")? */
static int scaled(const char *unit)
{
    if (strchr(unit, '@')) return 1;
    if (!strchr("0123456789.+-", unit[0])) return 0;
    return !(unit[0] == '1' && unit[1] == '/');
}

static lsa_unit_status convert_in(ut_system *s, double value, const char *unit, const char *to,
                                  double *out)
{
    if (scaled(unit)) return LSA_UNIT_SCALED;
    ut_unit *from = parse(s, unit);
    if (!from) return LSA_UNIT_UNKNOWN;
    ut_unit *target = to == lsa_unit_any ? si_unit_of(s, from) : parse(s, to);
    cv_converter *c = target ? ut_get_converter(from, target) : NULL;
    lsa_unit_status status = LSA_UNIT_MISMATCH;
    if (c) {
        *out = cv_convert_double(c, value);
        cv_free(c);
        status = LSA_UNIT_OK;
    }
    release(s, target);
    release(s, from);
    return status;
}

lsa_unit_status lsa_unit_convert(double value, const char *unit, const char *to, double *out)
{
    pthread_mutex_lock(&lock);
    /* UDUNITS-2 reports to stderr; the caller reports through lsa_diag. */
    ut_error_message_handler previous = ut_set_error_message_handler(ut_ignore);
    ut_system *s = system_get();
    lsa_unit_status status = s ? convert_in(s, value, unit, to, out) : LSA_UNIT_NO_SYSTEM;
    ut_set_error_message_handler(previous);
    pthread_mutex_unlock(&lock);
    return status;
}
