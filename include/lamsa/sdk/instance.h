/* SPDX-License-Identifier: MIT */
/*
 * <lamsa/sdk/instance.h> — what most plugins do alike (plugin ABI §7, §13):
 * the instance is one heap block, which create fills and checks on the
 * stack and then copies to the heap (telling the host when memory runs
 * out), and which destroy frees; and a versioned struct (struct_size
 * first) has a field only if its struct_size covers it.
 *
 * Part of the plugin SDK, installed with <lamsa/plugin.h> and used by the
 * built-in plugins: header-only (static inline), compiled into each module
 * with hidden visibility, so nothing here is part of the binary ABI.
 */
#ifndef LAMSA_SDK_INSTANCE_H
#define LAMSA_SDK_INSTANCE_H

#include <lamsa/plugin.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* create's result: a heap copy of the `size` bytes at `instance`, the
 * instance create has filled and checked; NULL after host->error ("out of
 * memory"). */
static inline lamsa_instance *lamsa_instance_copy(const lamsa_host *host, const void *instance,
                                                  size_t size)
{
    lamsa_instance *self = (lamsa_instance *)malloc(size); /* C and C++ */
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
    memcpy(self, instance, size);
    return self;
}

/* lamsa_component.destroy of an instance that lamsa_instance_copy made. */
static inline void lamsa_instance_free(lamsa_instance *self) { free(self); }

/* Whether field f of *s, a struct of type `type` whose owner declared
 * s->struct_size, lies within that size (plugin ABI §13: a field appended
 * by a later minor exists only if struct_size covers it). */
#define LAMSA_STRUCT_HAS_FIELD(type, s, f) (offsetof(type, f) + sizeof(s)->f <= (s)->struct_size)

#endif /* LAMSA_SDK_INSTANCE_H */
