/* lying_spring.h — the descriptor of the loader test plugins here: the
 * minimal spring (tests/plugins/broken/minimal_spring.h) over the
 * parameter table PARAMS, with the count and entry size each declares. */
#ifndef LAMSA_TEST_LYING_SPRING_H
#define LAMSA_TEST_LYING_SPRING_H

#include "minimal_spring.h"

#define LYING_SPRING_DESCRIPTOR(NAME, PARAMS, COUNT, SIZE)                                         \
    static const lamsa_component descriptor = {                                                    \
        .abi_major = LAMSA_ABI_MAJOR,                                                              \
        .abi_minor = LAMSA_ABI_MINOR,                                                              \
        .struct_size = sizeof(lamsa_component),                                                    \
        .kind = LAMSA_KIND_SPRING,                                                                 \
        .name = (NAME),                                                                            \
        .version = "1.0.0",                                                                        \
        .summary = "Loader test spring",                                                           \
        .citation = "none (test)",                                                                 \
        .params = (PARAMS),                                                                        \
        .param_count = (COUNT),                                                                    \
        .param_size = (SIZE),                                                                      \
        .create = minimal_create,                                                                  \
        .destroy = minimal_destroy,                                                                \
        .spring = &minimal_spring_api,                                                             \
    };

#endif
