/* many_params — loader test plugin with 1000 parameters p000 ... p999,
 * distinct (it loads, and quickly: names are checked by sorting), or with
 * REPEAT_LAST defined the last one named p000 again (refused). */
#include "lying_spring.h"

/* The macro table is laid out by hand: clang-format cannot lay out macro
 * calls without separators stably. */
/* clang-format off */
#define PARAM(n) {"p" #n, "1", 0.0, 0.0, 1.0, 0u, "A test parameter."},
#define PARAMS10(n)                                                                    \
    PARAM(n##0) PARAM(n##1) PARAM(n##2) PARAM(n##3) PARAM(n##4)                        \
    PARAM(n##5) PARAM(n##6) PARAM(n##7) PARAM(n##8) PARAM(n##9)
#define PARAMS100(n)                                                                   \
    PARAMS10(n##0) PARAMS10(n##1) PARAMS10(n##2) PARAMS10(n##3) PARAMS10(n##4)         \
    PARAMS10(n##5) PARAMS10(n##6) PARAMS10(n##7) PARAMS10(n##8) PARAMS10(n##9)

static const lamsa_param params[] = {
    PARAMS100(0) PARAMS100(1) PARAMS100(2) PARAMS100(3) PARAMS100(4)
    PARAMS100(5) PARAMS100(6) PARAMS100(7) PARAMS100(8)
    PARAMS10(90) PARAMS10(91) PARAMS10(92) PARAMS10(93) PARAMS10(94)
    PARAMS10(95) PARAMS10(96) PARAMS10(97) PARAMS10(98)
    PARAM(990) PARAM(991) PARAM(992) PARAM(993) PARAM(994)
    PARAM(995) PARAM(996) PARAM(997) PARAM(998)
#ifdef REPEAT_LAST
    PARAM(000)
#else
    PARAM(999)
#endif
};
/* clang-format on */

MINIMAL_SPRING_API

#ifdef REPEAT_LAST
#define NAME "many_params_repeated_spring"
#else
#define NAME "many_params_spring"
#endif
LYING_SPRING_DESCRIPTOR(NAME, params, sizeof params / sizeof params[0], sizeof(lamsa_param))

MINIMAL_SPRING_ENTRY
