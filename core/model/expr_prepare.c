/* expr_prepare.c — each expression parameter parsed (expr_syntax.h) and
 * its names resolved — "role.param" to a component parameter, a plain
 * name to a free variable of the sweep.  An expression with a problem is
 * reported at the character in the file where it is (at the scalar when
 * that is not known: a --set, a scalar with escapes or on several lines)
 * and left unparsed. */
#include <stdlib.h>
#include <string.h>

#include "expr_syntax.h"
#include "loader.h"

typedef struct prepare {
    lsa_loader *ld;
    lsa_expression *e;
    lsa_expr_parse parse;
    lsa_names free_variables;
} prepare;

/* The position of byte `offset` of the expression's text: its column
 * counts characters, not the bytes of a UTF-8 one. */
static lsa_pos text_pos(const lsa_expression *e, size_t offset)
{
    lsa_pos pos = e->pos;
    if (e->text_column <= 0) return pos;
    pos.column = e->text_column;
    for (size_t i = 0; i < offset && e->text[i]; i++)
        pos.column += ((unsigned char)e->text[i] & 0xC0u) != 0x80u;
    return pos;
}

/* "<param> in <where>: <message>" at byte `offset` of the expression. */
static int report_at(const prepare *p, size_t offset, const lsa_text *message)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_expression_where(&t, p->ld, p->e);
    lsa_text_addf(&t, ": %s", lsa_text_str(message));
    lsa_diag_error(p->ld->diag, text_pos(p->e, offset), "%s", lsa_text_str(&t));
    return -1;
}

/* ... at the expression's start. */
static int report(const prepare *p, const lsa_text *message) { return report_at(p, 0, message); }

/* ... at the name's first occurrence. */
static int report_name(const prepare *p, const char *name, const lsa_text *message)
{
    return report_at(p, lsa_expr_name_offset(p->e->text, name), message);
}

static int syntax_error(const prepare *p, size_t offset, const char *why)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "invalid expression ");
    lsa_text_quote(&t, p->e->text, strlen(p->e->text));
    lsa_text_addf(&t, ": %s", why);
    return report_at(p, offset, &t);
}

/* ---- plain names: free variables ---- */

/* The component parameters called `name` ("mass": "'spring.mass',
 * 'latch.mass' or 'load.mass'") appended to `refs`; how many. */
static int params_called(const lsa_loader *ld, const char *name, lsa_text *refs)
{
    int found[LSA_ROLE_COUNT], n = 0;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const lamsa_component *c = ld->model->component[r].desc;
        found[r] = c ? lsa_param_index(c, name) : -1;
        n += found[r] >= 0;
    }
    for (int r = 0, k = 0; r < LSA_ROLE_COUNT; r++) {
        if (found[r] < 0) continue;
        lsa_text_addf(refs, "%s'", k == 0 ? "" : k == n - 1 ? " or " : ", ");
        lsa_text_ref(refs, ld->model, r, found[r]);
        lsa_text_addf(refs, "'");
        k++;
    }
    return n;
}

static void plain_hint(const prepare *p, const char *name, lsa_text *t)
{
    lsa_text refs;
    lsa_text_init(&refs);
    const char *near = lsa_suggest(name, &p->free_variables);
    if (near) {
        lsa_text_addf(t, "; did you mean '%s'?", near);
    } else if (params_called(p->ld, name, &refs) > 0) {
        lsa_text_addf(t,
                      "; a parameter is written SECTION.PARAMETER: did "
                      "you mean %s?",
                      lsa_text_str(&refs));
    } else if (p->free_variables.count == 0) {
        lsa_text_addf(t, "; a name without a dot must be a free variable of "
                         "the sweep: section, and there are none");
    } else {
        lsa_text_addf(t, "; the free variables of the sweep: section are ");
        lsa_text_names(t, &p->free_variables);
    }
}

static int resolve_plain(prepare *p, const char *name, lsa_expression_input *in)
{
    int axis = lsa_sweep_free_variable(&p->ld->model->sweep, name);
    if (axis >= 0) {
        *in = (lsa_expression_input){-1, -1, axis};
        return 0;
    }
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown name ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_addf(&t, " in the expression");
    plain_hint(p, name, &t);
    return report_name(p, name, &t);
}

/* ---- role.param names ---- */

static int self_reference(const prepare *p, const char *name)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "the expression uses %s itself", name);
    return report_name(p, name, &t);
}

static int resolve_dotted(prepare *p, const char *name, lsa_expression_input *in)
{
    lsa_text hint;
    lsa_text_init(&hint);
    int role = -1, param = -1;
    switch (lsa_ref_find(p->ld, name, &p->free_variables, &role, &param, &hint)) {
    case LSA_REF_FOUND:
        if (role == p->e->role && param == p->e->param) return self_reference(p, name);
        *in = (lsa_expression_input){role, param, -1};
        return 0;
    case LSA_REF_SKIP: return -1; /* that section's error has been reported */
    default: {
        lsa_text t;
        lsa_text_init(&t);
        lsa_text_addf(&t, "unknown name ");
        lsa_text_quote(&t, name, strlen(name));
        lsa_text_addf(&t, " in the expression%s", lsa_text_str(&hint));
        return report_name(p, name, &t);
    }
    }
}

static int resolve_names(prepare *p, lsa_expression_input *inputs)
{
    int status = 0;
    for (size_t i = 0; i < p->parse.nnames; i++) {
        const char *name = p->parse.names[i];
        int s = strchr(name, '.') ? resolve_dotted(p, name, &inputs[i])
                                  : resolve_plain(p, name, &inputs[i]);
        if (s != 0) status = -1;
    }
    return status;
}

/* ---- the expression ---- */

static int too_many_names(const prepare *p)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t,
                  "the expression uses %zu different names; at most %d "
                  "are supported",
                  p->parse.nnames, LSA_EXPR_MAX_NAMES);
    return report(p, &t);
}

static int out_of_memory(const prepare *p)
{
    lsa_diag_error(p->ld->diag, p->e->pos, "out of memory");
    return -1;
}

/* The parse's names move into the expression. */
static void finish(prepare *p, lsa_expression_input *inputs)
{
    lsa_expression *e = p->e;
    e->parsed = 1;
    e->names = p->parse.names;
    e->nnames = p->parse.nnames;
    e->inputs = inputs;
    p->parse.names = NULL;
    p->parse.nnames = 0;
}

static void prepare_one(prepare *p)
{
    lsa_diag why;
    lsa_diag_init(&why);
    size_t where = 0;
    if (lsa_expr_parse_text(p->e->text, &p->parse, &why, &where) != 0) {
        syntax_error(p, where, lsa_diag_last_error(&why));
        lsa_diag_free(&why);
        return;
    }
    if (p->parse.nnames > LSA_EXPR_MAX_NAMES) {
        too_many_names(p);
    } else {
        size_t n = p->parse.nnames ? p->parse.nnames : 1;
        lsa_expression_input *inputs = calloc(n, sizeof *inputs);
        if (!inputs)
            out_of_memory(p);
        else if (resolve_names(p, inputs) != 0)
            free(inputs);
        else
            finish(p, inputs);
    }
    lsa_expr_parse_free(&p->parse);
}

static int uses_axis(const lsa_sweep *s, size_t k)
{
    for (size_t i = 0; i < s->nexpressions; i++)
        for (size_t j = 0; s->expressions[i].inputs && j < s->expressions[i].nnames; j++)
            if (s->expressions[i].inputs[j].axis == (int)k) return 1;
    return 0;
}

/* A free variable no expression uses only repeats the other axes' points. */
static void warn_unused(lsa_loader *ld)
{
    const lsa_sweep *s = &ld->model->sweep;
    for (size_t k = 0; k < s->naxes; k++)
        if (!strchr(s->axes[k].name, '.') && !uses_axis(s, k))
            lsa_diag_warning(ld->diag, s->axes[k].pos,
                             "sweep: the free variable '%s' is used by no "
                             "expression (its values only repeat the other "
                             "axes' points)",
                             s->axes[k].name);
}

void lsa_expressions_prepare(lsa_loader *ld)
{
    lsa_sweep *s = &ld->model->sweep;
    prepare p;
    memset(&p, 0, sizeof p);
    p.ld = ld;
    lsa_names_init(&p.free_variables);
    for (size_t k = 0; k < s->naxes; k++)
        if (!strchr(s->axes[k].name, '.')) lsa_names_add(&p.free_variables, s->axes[k].name);
    for (size_t i = 0; i < s->nexpressions; i++) {
        p.e = &s->expressions[i];
        if (p.e->text) /* NULL only after running out of memory */
            prepare_one(&p);
    }
    lsa_names_free(&p.free_variables);
    if (lsa_loader_clean(ld)) warn_unused(ld);
}
