/* context.c — the C API's contexts (<lamsa/lamsa.h>): the plugin registry
 * and the messages of everything done through it. */
#include "api/api.h"

#include <pthread.h>
#include <stdlib.h>

#include "lamsa_config.h"
#include "solver/results.h"

struct lamsa_context {
    lsa_diag diag;
    pthread_mutex_t diag_lock; /* simulations of it may run concurrently */
    lsa_registry *registry;
};

#define API_EXPORT __attribute__((visibility("default")))

API_EXPORT const char *lamsa_version(void) { return LAMSA_VERSION; }

API_EXPORT lamsa_context *lamsa_context_new(const char *plugin_path)
{
    lamsa_context *ctx = calloc(1, sizeof *ctx);
    if (!ctx) return NULL;
    lsa_diag_init(&ctx->diag);
    pthread_mutex_init(&ctx->diag_lock, NULL);
    const char *dirs[3];
    size_t n = lsa_plugin_search_path(plugin_path, dirs);
    /* only plugin_path is named explicitly (may be relative; docs/plugin-abi.md §17) */
    lsa_registry_options options = {0, plugin_path && *plugin_path ? 1u : 0u};
    ctx->registry = lsa_registry_open_with(dirs, n, &options, &ctx->diag);
    if (!ctx->registry) {
        lamsa_context_free(ctx);
        return NULL;
    }
    return ctx;
}

API_EXPORT void lamsa_context_free(lamsa_context *ctx)
{
    if (!ctx) return;
    lsa_registry_close(ctx->registry);
    lsa_diag_free(&ctx->diag);
    pthread_mutex_destroy(&ctx->diag_lock);
    free(ctx);
}

const lsa_registry *lsa_api_registry(const lamsa_context *ctx) { return ctx->registry; }

void lsa_api_hand_on(lamsa_context *ctx, lsa_diag *from)
{
    pthread_mutex_lock(&ctx->diag_lock);
    lsa_diag_append(&ctx->diag, from);
    pthread_mutex_unlock(&ctx->diag_lock);
    lsa_diag_free(from);
    lsa_diag_init(from);
}

API_EXPORT size_t lamsa_message_count(const lamsa_context *ctx) { return ctx->diag.count; }

API_EXPORT const char *lamsa_message(const lamsa_context *ctx, size_t index)
{
    return index < ctx->diag.count ? ctx->diag.messages[index] : NULL;
}

API_EXPORT const char *lamsa_message_parts(const lamsa_context *ctx, size_t index, int *is_error,
                                           const char **file, int *line, int *column)
{
    if (index >= ctx->diag.count) return NULL;
    const lsa_pos *pos = &ctx->diag.pos[index];
    if (is_error) *is_error = ctx->diag.severity[index] == LSA_SEVERITY_ERROR;
    if (file) *file = pos->file;
    if (line) *line = pos->line;
    if (column) *column = pos->column;
    return lsa_diag_text(&ctx->diag, index);
}

API_EXPORT const char *lamsa_status_name(lamsa_status status) { return lsa_status_name(status); }
