/* role_section.c — one component section (loading_motor:, spring:, ...):
 * "plugin:" plus that plugin's parameters. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "base/suggest.h"

typedef struct section_walk {
    lsa_loader *ld;
    lsa_role role;
    const char *where;
} section_walk;

static lsa_model_component *component(const lsa_loader *ld, lsa_role role)
{
    return &ld->model->component[role];
}

void lsa_role_where(lsa_text *t, const lsa_loader *ld, lsa_role role)
{
    const lamsa_component *c = component(ld, role)->desc;
    if (c)
        lsa_text_addf(t, "%s (%s)", lsa_role_name(role), c->name);
    else
        lsa_text_addf(t, "%s", lsa_role_name(role));
}

/* A misspelt parameter counts as given (at the misspelling), so that the
 * "unknown parameter" error is not followed by a "missing" one for it. */
static void claim_near_miss(lsa_model_component *mc, const char *near, lsa_pos pos)
{
    int index = near ? lsa_param_index(mc->desc, near) : -1;
    if (index >= 0 && !mc->value_pos[index].file) mc->value_pos[index] = pos;
}

int lsa_role_param_find(lsa_loader *ld, lsa_role role, const char *name, lsa_pos pos)
{
    lsa_model_component *mc = component(ld, role);
    int index = lsa_param_index(mc->desc, name);
    if (index >= 0) return index;
    lsa_names names;
    lsa_names_init(&names);
    lsa_names_add(&names, "plugin");
    for (uint32_t i = 0; i < mc->desc->param_count; i++)
        lsa_names_add(&names, lsa_param_at(mc->desc, i)->name);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown parameter ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_addf(&t, " in ");
    lsa_role_where(&t, ld, role);
    lsa_text_suggestion(&t, name, &names, "parameters");
    claim_near_miss(mc, lsa_suggest(name, &names), pos);
    lsa_names_free(&names);
    lsa_diag_error(ld->diag, pos, "%s", lsa_text_str(&t));
    return -1;
}

void lsa_role_param_assign(lsa_loader *ld, lsa_role role, int index, const lsa_value_src *src)
{
    lsa_model_component *mc = component(ld, role);
    mc->value_pos[index] = src->pos;
    if (lsa_expression_given(src)) {
        lsa_expression_record(ld, role, index, src);
        mc->values[index] = NAN; /* until evaluated */
        return;
    }
    lsa_expression_forget(ld, role, index);
    lsa_param_rule rule = {lsa_param_at(mc->desc, (uint32_t)index), 0};
    lsa_text where;
    lsa_text_init(&where);
    lsa_role_where(&where, ld, role);
    lsa_value_read(ld->diag, src, lsa_text_str(&where), rule, &mc->values[index]);
}

static void read_param(void *context, const char *name, yaml_node_t *key, yaml_node_t *value)
{
    section_walk *w = context;
    if (strcmp(name, "plugin") == 0) return;
    lsa_pos pos = lsa_ydoc_pos(w->ld->ydoc, key);
    int index = lsa_role_param_find(w->ld, w->role, name, pos);
    if (index < 0) return;
    lsa_value_src src = lsa_ydoc_value(w->ld->ydoc, value);
    lsa_role_param_assign(w->ld, w->role, index, &src);
}

static int allocate_values(lsa_loader *ld, lsa_model_component *mc)
{
    size_t n = mc->desc->param_count ? mc->desc->param_count : 1;
    mc->values = calloc(n, sizeof *mc->values);
    mc->value_pos = calloc(n, sizeof *mc->value_pos);
    if (mc->values && mc->value_pos) return 0;
    free(mc->values);
    free(mc->value_pos);
    mc->values = NULL;
    mc->value_pos = NULL;
    mc->desc = NULL;
    lsa_diag_error(ld->diag, mc->pos, "out of memory");
    return -1;
}

static void not_a_section(lsa_loader *ld, lsa_role role, yaml_node_t *value)
{
    int empty = lsa_ydoc_is_null(value);
    lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, value),
                   "section '%s' must be a mapping ({plugin: NAME, "
                   "parameter: value, ...}), got %s",
                   lsa_role_name(role), empty ? "no value" : lsa_ydoc_kind(value));
}

void lsa_role_section_read(lsa_loader *ld, int role_arg, yaml_node_t *key, yaml_node_t *value)
{
    lsa_role role = (lsa_role)role_arg;
    lsa_model_component *mc = component(ld, role);
    mc->pos = lsa_ydoc_pos(ld->ydoc, key);
    if (value->type != YAML_MAPPING_NODE) {
        not_a_section(ld, role, value);
        return;
    }
    yaml_node_t *plugin = lsa_ydoc_lookup(ld->ydoc, value, "plugin", NULL);
    if (!plugin) {
        lsa_plugin_missing(ld, role, mc->pos);
        return;
    }
    mc->desc = lsa_plugin_choose(ld, role, plugin, &mc->plugin_path);
    if (!mc->desc || allocate_values(ld, mc) != 0) return;
    lsa_text where;
    lsa_text_init(&where);
    lsa_role_where(&where, ld, role);
    section_walk w = {ld, role, lsa_text_str(&where)};
    lsa_ydoc_each_pair(ld->ydoc, value, w.where, ld->diag, read_param, &w);
}

/* "<doc> (<unit>)", without the doc's final full stop. */
static void add_doc(lsa_text *t, const lamsa_param *p)
{
    const char *doc = p->doc ? p->doc : "";
    size_t n = strlen(doc);
    if (n > 0 && doc[n - 1] == '.') n--;
    lsa_text_addf(t, "%.*s", (int)n, doc);
    if (p->unit && p->unit[0]) lsa_text_addf(t, "%s(%s)", n ? " " : "", p->unit);
}

static void missing_required(lsa_loader *ld, lsa_role role, const lamsa_param *p)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "missing required parameter '%s' in ", p->name);
    lsa_role_where(&t, ld, role);
    lsa_text_addf(&t, ": ");
    add_doc(&t, p);
    lsa_diag_error(ld->diag, component(ld, role)->pos, "%s", lsa_text_str(&t));
}

void lsa_role_finish(lsa_loader *ld, lsa_role role)
{
    lsa_model_component *mc = component(ld, role);
    if (!mc->desc || !mc->values) return;
    for (uint32_t i = 0; i < mc->desc->param_count; i++) {
        if (mc->value_pos[i].file) continue;
        const lamsa_param *p = lsa_param_at(mc->desc, i);
        if (p->flags & LAMSA_PARAM_REQUIRED) missing_required(ld, role, p);
        mc->values[i] =
            (p->flags & (LAMSA_PARAM_DERIVED | LAMSA_PARAM_REQUIRED)) ? NAN : p->default_value;
    }
}
