/* xmlcheck.h -- an XML well-formedness checker for the plot tests (no
 * external tools).  It checks what the SVG output relies on: UTF-8
 * text without control characters, one root element, tag nesting,
 * names, attribute syntax and quoting, no duplicate attributes, entity
 * and character references, comments, CDATA, processing instructions
 * (the XML declaration only at the start).  DOCTYPE is refused. */
#ifndef FCSIM_XMLCHECK_H
#define FCSIM_XMLCHECK_H

#include <stddef.h>

/* 0 when buf[0..len) is well-formed; otherwise -1 and msg holds
 * "LINE:COL: what is wrong" (msg may be NULL). */
int xml_check(const char *buf, size_t len, char *msg, size_t size);

#endif
