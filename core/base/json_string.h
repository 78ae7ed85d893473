/* json_string.h — a JSON string literal of any C string (RFC 8259),
 * valid UTF-8 whatever its bytes: every layer that writes JSON uses it. */
#ifndef LSA_BASE_JSON_STRING_H
#define LSA_BASE_JSON_STRING_H

#include <stddef.h>
#include <stdio.h>

/* Length of the well-formed UTF-8 sequence at s (RFC 3629, section 4:
 * no overlong forms, no surrogates, nothing above U+10FFFF), 0 if none. */
size_t lsa_utf8_length(const unsigned char *s);

void lsa_json_string(FILE *f, const char *s);

#endif
