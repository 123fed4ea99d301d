/* xmlcheck.c -- XML well-formedness checker (see xmlcheck.h). */
#include "xmlcheck.h"

#include <stdio.h>
#include <string.h>

#define MAX_DEPTH 256
#define MAX_ATTRS 64

typedef struct span {
    size_t at, n;
} span;

typedef struct xml {
    const unsigned char *s;
    size_t len, pos;
    char *msg;
    size_t size;
    span stack[MAX_DEPTH];
    int depth;
    int roots;
} xml;

/* Record the first error at byte `at`; returns -1. */
static int fail_at(xml *x, size_t at, const char *what)
{
    size_t i, line = 1, col = 1;
    for (i = 0; i < at && i < x->len; i++) {
        if (x->s[i] == '\n') {
            line++;
            col = 1;
        } else if ((x->s[i] & 0xC0) != 0x80) {
            col++;
        }
    }
    if (x->msg && x->size)
        snprintf(x->msg, x->size, "%zu:%zu: %s", line, col, what);
    return -1;
}

static int fail(xml *x, const char *what) { return fail_at(x, x->pos, what); }

static int at_end(const xml *x) { return x->pos >= x->len; }

static int starts(const xml *x, const char *lit)
{
    size_t n = strlen(lit);
    return x->len - x->pos >= n && memcmp(x->s + x->pos, lit, n) == 0;
}

static int is_ws(unsigned c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

static void skip_ws(xml *x)
{
    while (!at_end(x) && is_ws(x->s[x->pos]))
        x->pos++;
}

/* UTF-8 and allowed characters over the whole document; 0 or -1. */
static int check_chars(xml *x)
{
    size_t i = 0;
    while (i < x->len) {
        unsigned c = x->s[i], cp, k, need;
        if (c < 0x80) {
            if (c < 0x20 && !is_ws(c))
                return fail_at(x, i, "control character (not allowed in XML)");
            i++;
            continue;
        }
        need = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
        if (need == 0 || c > 0xF4 || i + need > x->len)
            return fail_at(x, i, "invalid UTF-8");
        cp = c & (0xFFu >> (need + 1));
        for (k = 1; k < need; k++) {
            if ((x->s[i + k] & 0xC0) != 0x80)
                return fail_at(x, i, "invalid UTF-8");
            cp = (cp << 6) | (x->s[i + k] & 0x3Fu);
        }
        if ((need == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) ||
            (need == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
            cp == 0xFFFE || cp == 0xFFFF)
            return fail_at(x, i, "invalid UTF-8 (overlong, surrogate or "
                                 "non-character)");
        i += need;
    }
    return 0;
}

static int name_start(unsigned c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
           c == ':' || c >= 0x80;
}

static int name_char(unsigned c)
{
    return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

/* A name at the position; 0 or -1. */
static int parse_name(xml *x, span *out, const char *what)
{
    out->at = x->pos;
    if (at_end(x) || !name_start(x->s[x->pos]))
        return fail(x, what);
    while (!at_end(x) && name_char(x->s[x->pos]))
        x->pos++;
    out->n = x->pos - out->at;
    return 0;
}

static int valid_char(unsigned long v)
{
    return v == 0x9 || v == 0xA || v == 0xD || (v >= 0x20 && v <= 0xD7FF) ||
           (v >= 0xE000 && v <= 0xFFFD) || (v >= 0x10000 && v <= 0x10FFFF);
}

/* A reference at '&': predefined entity or character reference. */
static int parse_reference(xml *x)
{
    static const char *const ents[] = {"amp;", "lt;", "gt;", "quot;", "apos;"};
    size_t start = x->pos, i;
    unsigned long v = 0;
    int hex, digits = 0;
    x->pos++;
    for (i = 0; i < 5; i++)
        if (starts(x, ents[i])) {
            x->pos += strlen(ents[i]);
            return 0;
        }
    if (!starts(x, "#"))
        return fail_at(x, start, "'&' that does not start &amp; &lt; &gt; "
                                 "&quot; &apos; or &#...; (escape it as "
                                 "&amp;)");
    x->pos++;
    hex = starts(x, "x");
    x->pos += (size_t)hex;
    for (; !at_end(x) && x->s[x->pos] != ';'; x->pos++, digits++) {
        unsigned c = x->s[x->pos];
        int d = c >= '0' && c <= '9' ? (int)(c - '0')
              : hex && c >= 'a' && c <= 'f' ? (int)(c - 'a' + 10)
              : hex && c >= 'A' && c <= 'F' ? (int)(c - 'A' + 10) : -1;
        if (d < 0 || v > 0x10FFFF)
            return fail_at(x, start, "bad character reference");
        v = v * (hex ? 16u : 10u) + (unsigned long)d;
    }
    if (at_end(x) || digits == 0 || !valid_char(v))
        return fail_at(x, start, "bad character reference");
    x->pos++;
    return 0;
}

/* A quoted attribute value. */
static int parse_value(xml *x)
{
    unsigned q;
    if (at_end(x) || (x->s[x->pos] != '"' && x->s[x->pos] != '\''))
        return fail(x, "attribute value without quotes");
    q = x->s[x->pos++];
    while (!at_end(x) && x->s[x->pos] != q) {
        if (x->s[x->pos] == '<')
            return fail(x, "'<' inside an attribute value (escape it as &lt;)");
        if (x->s[x->pos] == '&') {
            if (parse_reference(x) < 0)
                return -1;
        } else {
            x->pos++;
        }
    }
    if (at_end(x))
        return fail(x, "unterminated attribute value");
    x->pos++;
    return 0;
}

static int same_name(const xml *x, span a, span b)
{
    return a.n == b.n && memcmp(x->s + a.at, x->s + b.at, a.n) == 0;
}

/* Attributes up to '>' or '/>'; *empty is set for '/>'. */
static int parse_attrs(xml *x, int *empty)
{
    span names[MAX_ATTRS];
    int n = 0, i;
    for (;;) {
        size_t before = x->pos;
        skip_ws(x);
        if (starts(x, "/>") || starts(x, ">")) {
            *empty = starts(x, "/>");
            x->pos += *empty ? 2 : 1;
            return 0;
        }
        if (at_end(x))
            return fail(x, "unterminated start tag");
        if (x->pos == before)
            return fail(x, "attributes must be separated by white space");
        if (n == MAX_ATTRS)
            return fail(x, "too many attributes for this checker");
        if (parse_name(x, &names[n], "bad attribute name") < 0)
            return -1;
        for (i = 0; i < n; i++)
            if (same_name(x, names[i], names[n]))
                return fail_at(x, names[n].at, "duplicate attribute");
        n++;
        skip_ws(x);
        if (!starts(x, "="))
            return fail(x, "attribute without '=' and a value");
        x->pos++;
        skip_ws(x);
        if (parse_value(x) < 0)
            return -1;
    }
}

static int parse_start_tag(xml *x)
{
    span name;
    int empty = 0;
    x->pos++; /* '<' */
    if (parse_name(x, &name, "bad element name") < 0 || parse_attrs(x, &empty) < 0)
        return -1;
    if (x->depth == 0 && x->roots++ > 0)
        return fail_at(x, name.at - 1, "a second root element");
    if (empty)
        return 0;
    if (x->depth == MAX_DEPTH)
        return fail(x, "elements nested too deeply for this checker");
    x->stack[x->depth++] = name;
    return 0;
}

static int parse_end_tag(xml *x)
{
    span name;
    size_t at = x->pos;
    x->pos += 2;
    if (parse_name(x, &name, "bad end-tag name") < 0)
        return -1;
    skip_ws(x);
    if (!starts(x, ">"))
        return fail(x, "end tag without '>'");
    x->pos++;
    if (x->depth == 0)
        return fail_at(x, at, "end tag without a start tag");
    if (!same_name(x, x->stack[x->depth - 1], name))
        return fail_at(x, at, "end tag does not match the open element");
    x->depth--;
    return 0;
}

/* Skip to just past `end`; `what` names the construct for errors. */
static int skip_past(xml *x, const char *end, const char *what)
{
    size_t start = x->pos;
    while (!at_end(x) && !starts(x, end))
        x->pos++;
    if (at_end(x))
        return fail_at(x, start, what);
    x->pos += strlen(end);
    return 0;
}

static int parse_comment(xml *x)
{
    size_t start = x->pos;
    x->pos += 4;
    while (!at_end(x) && !starts(x, "--"))
        x->pos++;
    if (!starts(x, "-->"))
        return fail_at(x, start, at_end(x) ? "unterminated comment"
                                           : "'--' inside a comment");
    x->pos += 3;
    return 0;
}

static int parse_pi(xml *x)
{
    span name;
    size_t start = x->pos;
    x->pos += 2;
    if (parse_name(x, &name, "bad processing-instruction name") < 0)
        return -1;
    if (name.n == 3 && (x->s[name.at] | 0x20) == 'x' &&
        (x->s[name.at + 1] | 0x20) == 'm' && (x->s[name.at + 2] | 0x20) == 'l' &&
        start != 0)
        return fail_at(x, start, "the XML declaration must come first");
    return skip_past(x, "?>", "unterminated processing instruction");
}

/* Character data up to the next '<'. */
static int parse_text(xml *x)
{
    while (!at_end(x) && x->s[x->pos] != '<') {
        if (x->depth == 0 && !is_ws(x->s[x->pos]))
            return fail(x, "text outside the root element");
        if (starts(x, "]]>"))
            return fail(x, "']]>' in text");
        if (x->s[x->pos] == '&') {
            if (parse_reference(x) < 0)
                return -1;
        } else {
            x->pos++;
        }
    }
    return 0;
}

static int parse_markup(xml *x)
{
    if (starts(x, "<!--"))
        return parse_comment(x);
    if (starts(x, "<![CDATA[")) {
        if (x->depth == 0)
            return fail(x, "CDATA outside the root element");
        return skip_past(x, "]]>", "unterminated CDATA section");
    }
    if (starts(x, "<!"))
        return fail(x, "DOCTYPE and other declarations are not supported");
    if (starts(x, "<?"))
        return parse_pi(x);
    if (starts(x, "</"))
        return parse_end_tag(x);
    return parse_start_tag(x);
}

int xml_check(const char *buf, size_t len, char *msg, size_t size)
{
    xml x;
    memset(&x, 0, sizeof x);
    x.s = (const unsigned char *)buf;
    x.len = len;
    x.msg = msg;
    x.size = size;
    if (msg && size)
        msg[0] = '\0';
    if (check_chars(&x) < 0)
        return -1;
    while (!at_end(&x))
        if ((x.s[x.pos] == '<' ? parse_markup(&x) : parse_text(&x)) < 0)
            return -1;
    if (x.depth > 0)
        return fail_at(&x, x.stack[x.depth - 1].at - 1,
                       "element not closed by the end of the document");
    if (x.roots == 0)
        return fail(&x, "no root element");
    return 0;
}
