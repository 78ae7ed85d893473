/* ident.c — identifiers (ident.h). */
#include "ident.h"

static int ident_start(char c)
{
    return c == '_' || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

int lsa_is_identifier(const char *s)
{
    if (!s || !ident_start(*s)) return 0;
    for (; *s; s++)
        if (!ident_start(*s) && !(*s >= '0' && *s <= '9')) return 0;
    return 1;
}
