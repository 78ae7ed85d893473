/*
 * instance.h — what every built-in plugin does alike (plugin ABI §7, §13):
 * its instance is one heap block, which create fills and checks on the
 * stack and then copies to the heap (telling the host when memory runs
 * out), and which destroy frees; and a versioned struct (struct_size
 * first) has a field only if its struct_size covers it.
 *
 * Header-only (static inline), compiled into each module with hidden
 * visibility: not part of the plugin ABI.
 */
#ifndef LAMSA_INSTANCE_H
#define LAMSA_INSTANCE_H

#include <lamsa/plugin.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* create's result: a heap copy of the `size` bytes at `instance`, the
 * instance create has filled and checked; NULL after host->error ("out of
 * memory"). */
static inline lamsa_instance *instance_copy(const lamsa_host *host,
                                            const void *instance, size_t size)
{
    lamsa_instance *self = malloc(size);
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
    memcpy(self, instance, size);
    return self;
}

/* lamsa_component.destroy of an instance that instance_copy made. */
static inline void instance_free(lamsa_instance *self)
{
    free(self);
}

/* Whether field f of *s, a struct of type `type` whose owner declared
 * s->struct_size, lies within that size (plugin ABI §13: a field appended
 * by a later minor exists only if struct_size covers it). */
#define STRUCT_HAS_FIELD(type, s, f)                                          \
    (offsetof(type, f) + sizeof (s)->f <= (s)->struct_size)

#endif /* LAMSA_INSTANCE_H */
