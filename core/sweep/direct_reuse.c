/* direct_reuse.c — direct actuation's results shared between a sweep's
 * points (direct_reuse.h): an open-addressing hash table keyed by the
 * loading motor's and the load's components and values, bitwise. */
#include "sweep/direct_reuse.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Slots; at most half are filled (a map's distinct direct systems: one per
 * load mass of a 1000 x 1000 grid): 32 KiB of slots, ~0.25 KiB an entry. */
#define SLOTS 4096u
#define MAX_KEPT (SLOTS / 2)

/* What identifies a direct system: the two components, the breakpoints of
 * the whole system (the work budget, solver/budget.c) and the values. */
typedef struct key {
    const lamsa_component *motor, *load;
    uint32_t breakpoints, nvalues;
    double *values; /* the motor's, then the load's */
} key;

/* A result is kept without its 512-byte reason field, which is kept apart
 * (most results are ok, without one). */
#define HEAD_SIZE offsetof(lsa_result, reason)
#define TAIL_AT (offsetof(lsa_result, reason) + sizeof(((lsa_result *)0)->reason))
#define TAIL_SIZE (sizeof(lsa_result) - TAIL_AT)

typedef struct entry {
    uint64_t hash;
    key key;
    unsigned char head[HEAD_SIZE], tail[TAIL_SIZE];
    char *reason; /* NULL: "" */
} entry;

struct lsa_direct_reuse {
    pthread_mutex_t lock;
    size_t kept;
    entry *slot[SLOTS]; /* NULL: empty */
};

static void entry_free(entry *e)
{
    if (!e) return;
    free(e->key.values);
    free(e->reason);
    free(e);
}

lsa_direct_reuse *lsa_direct_reuse_new(void)
{
    lsa_direct_reuse *reuse = calloc(1, sizeof *reuse);
    if (reuse) pthread_mutex_init(&reuse->lock, NULL);
    return reuse;
}

void lsa_direct_reuse_free(lsa_direct_reuse *reuse)
{
    if (!reuse) return;
    for (size_t i = 0; i < SLOTS; i++) entry_free(reuse->slot[i]);
    pthread_mutex_destroy(&reuse->lock);
    free(reuse);
}

static uint32_t total_breakpoints(const lsa_system *sys)
{
    uint32_t n = 0;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) n += sys->part[r].nbreakpoints;
    return n;
}

/* sys's key, its values pointing into `storage` (≥ the two roles' counts). */
static key key_of(const lsa_system *sys, double *const values[LSA_ROLE_COUNT], double *storage)
{
    const lsa_part *motor = lsa_loading_motor(sys), *load = &sys->part[LSA_ROLE_LOAD];
    uint32_t nm = motor->desc->param_count, nl = load->desc->param_count;
    memcpy(storage, values[LSA_ROLE_LOADING_MOTOR], nm * sizeof *storage);
    memcpy(storage + nm, values[LSA_ROLE_LOAD], nl * sizeof *storage);
    return (key){motor->desc, load->desc, total_breakpoints(sys), nm + nl, storage};
}

/* FNV-1a over the key's bytes. */
static uint64_t hash_of(const key *k)
{
    uint64_t h = 14695981039346656037u;
    const unsigned char *parts[2] = {(const unsigned char *)k, (const unsigned char *)k->values};
    size_t sizes[2] = {offsetof(key, values), k->nvalues * sizeof *k->values};
    for (int p = 0; p < 2; p++)
        for (size_t i = 0; i < sizes[p]; i++) h = (h ^ parts[p][i]) * 1099511628211u;
    return h;
}

static int same_key(const key *a, const key *b)
{
    return memcmp(a, b, offsetof(key, values)) == 0 &&
           memcmp(a->values, b->values, a->nvalues * sizeof *a->values) == 0;
}

/* The slot holding k, or the empty one where it would go (linear probing;
 * never full, since at most half the slots are filled). */
static entry **slot_of(lsa_direct_reuse *reuse, const key *k, uint64_t hash)
{
    for (size_t i = hash % SLOTS;; i = (i + 1) % SLOTS) {
        entry *e = reuse->slot[i];
        if (!e || (e->hash == hash && same_key(&e->key, k))) return &reuse->slot[i];
    }
}

/* Values of the two roles at most: a component has ≤ 1024 parameters
 * (plugin-abi.md). */
#define MAX_KEY_VALUES 2048

int lsa_direct_reuse_find(lsa_direct_reuse *reuse, const lsa_system *sys,
                          double *const values[LSA_ROLE_COUNT], lsa_result *r)
{
    double storage[MAX_KEY_VALUES];
    key k = key_of(sys, values, storage);
    uint64_t hash = hash_of(&k);
    pthread_mutex_lock(&reuse->lock);
    const entry *e = *slot_of(reuse, &k, hash);
    int found = e != NULL;
    if (found) {
        memcpy(r, e->head, HEAD_SIZE);
        memcpy((unsigned char *)r + TAIL_AT, e->tail, TAIL_SIZE);
        snprintf(r->reason, sizeof r->reason, "%s", e->reason ? e->reason : "");
    }
    pthread_mutex_unlock(&reuse->lock);
    return found;
}

void lsa_direct_reuse_keep(lsa_direct_reuse *reuse, const lsa_system *sys,
                           double *const values[LSA_ROLE_COUNT], const lsa_result *r)
{
    double storage[MAX_KEY_VALUES];
    key k = key_of(sys, values, storage);
    size_t reason_size = strlen(r->reason) + 1;
    entry *e = calloc(1, sizeof *e);
    if (!e) return;
    *e = (entry){.hash = hash_of(&k), .key = k};
    e->key.values = malloc(k.nvalues * sizeof *k.values + 1);
    e->reason = reason_size > 1 ? malloc(reason_size) : NULL;
    if (!e->key.values || (reason_size > 1 && !e->reason)) {
        entry_free(e);
        return;
    }
    memcpy(e->key.values, k.values, k.nvalues * sizeof *k.values);
    if (e->reason) memcpy(e->reason, r->reason, reason_size);
    memcpy(e->head, r, HEAD_SIZE);
    memcpy(e->tail, (const unsigned char *)r + TAIL_AT, TAIL_SIZE);
    pthread_mutex_lock(&reuse->lock);
    entry **slot = slot_of(reuse, &k, e->hash);
    int kept = !*slot && reuse->kept < MAX_KEPT;
    if (kept) {
        *slot = e;
        reuse->kept++;
    }
    pthread_mutex_unlock(&reuse->lock);
    if (!kept) entry_free(e);
}
