/* The one JSON writer: summaries on stdout and the sweep journal's lines. The text
   grows in a buffer; nm_json_end() writes it to the writer's FILE, or keeps it for
   NMJsonGetText() when there is none. A failure to grow the buffer is remembered and
   the rest of the object is dropped. */
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "nemamorph/private/output.h"

/* Append printf-formatted text to the buffer, growing it as needed. */
static void append(NMJson *js, const char *fmt, ...)
{
  va_list ap;
  int     need;

  if (js->err) return;
  for (;;) {
    va_start(ap, fmt);
    need = vsnprintf(js->buf ? js->buf + js->len : NULL, js->buf ? js->cap - js->len : 0, fmt, ap);
    va_end(ap);
    if (need < 0) {
      js->err = PETSC_ERR_LIB;
      return;
    }
    if (js->buf && js->len + (size_t)need < js->cap) break;
    size_t cap = js->cap ? 2 * js->cap : 1024;
    while (cap <= js->len + (size_t)need) cap *= 2;
    char *grown;
    if ((js->err = PetscMalloc1(cap, &grown))) return;
    if (js->buf) memcpy(grown, js->buf, js->len + 1);
    else grown[0] = '\0';
    if ((js->err = PetscFree(js->buf))) return;
    js->buf = grown;
    js->cap = cap;
  }
  js->len += (size_t)need;
}

static void separator(NMJson *js)
{
  if (js->need_comma[js->depth]) append(js, ",");
  js->need_comma[js->depth] = 1;
}

static void quoted(NMJson *js, const char *s)
{
  append(js, "\"");
  for (; *s; s++) {
    const unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') append(js, "\\%c", c);
    else if (c < 0x20) append(js, "\\u%04x", c);
    else append(js, "%c", c);
  }
  append(js, "\"");
}

static void key(NMJson *js, const char *k)
{
  separator(js);
  if (k) {
    quoted(js, k);
    append(js, ":");
  }
}

/*
  nm_json_begin - start a JSON object.

  Not collective.

  Input:
+ js - the writer
- fp - where nm_json_end() writes the object, or NULL to keep it for NMJsonGetText()
*/
void nm_json_begin(NMJson *js, FILE *fp)
{
  js->fp            = fp;
  js->buf           = NULL;
  js->len           = 0;
  js->cap           = 0;
  js->err           = PETSC_SUCCESS;
  js->depth         = 0;
  js->need_comma[0] = 0;
  append(js, "{");
}

void nm_json_open(NMJson *js, const char *k, char bracket)
{
  key(js, k);
  append(js, "%c", bracket);
  js->depth++;
  js->need_comma[js->depth] = 0;
}

void nm_json_close(NMJson *js, char bracket)
{
  append(js, "%c", bracket);
  js->depth--;
}

/* Non-finite numbers have no JSON form: they are written as null. */
void nm_json_real(NMJson *js, const char *k, double value)
{
  key(js, k);
  if (isfinite(value)) append(js, "%.17g", value);
  else append(js, "null");
}

void nm_json_int(NMJson *js, const char *k, long value)
{
  key(js, k);
  append(js, "%ld", value);
}

void nm_json_bool(NMJson *js, const char *k, int value)
{
  key(js, k);
  append(js, value ? "true" : "false");
}

void nm_json_string(NMJson *js, const char *k, const char *value)
{
  key(js, k);
  quoted(js, value);
}

/*
  nm_json_end - close the object with a newline; with a FILE, write the text to it,
  flush it and free the buffer.

  Not collective.
*/
void nm_json_end(NMJson *js)
{
  append(js, "}\n");
  if (!js->fp) return;
  if (!js->err) fwrite(js->buf, 1, js->len, js->fp);
  fflush(js->fp);
  (void)PetscFree(js->buf);
  js->len = js->cap = 0;
}

/*
  NMJsonGetText - hand over the text of a writer begun without a FILE.

  Not collective.

  Input:
. js - the writer, after nm_json_end()

  Output:
+ text - the object and its newline, NUL-terminated (PetscFree() it)
- len  - its length in bytes (may be NULL)
*/
PetscErrorCode NMJsonGetText(NMJson *js, char **text, size_t *len)
{
  PetscFunctionBeginUser;
  PetscCheck(!js->fp, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "NMJsonGetText: the writer writes to a FILE; begin it with a NULL FILE to get its text");
  if (js->err) PetscCall(PetscFree(js->buf));
  PetscCheck(!js->err, PETSC_COMM_SELF, js->err, "NMJsonGetText: the JSON text could not be built (out of memory)");
  *text = js->buf;
  if (len) *len = js->len;
  js->buf = NULL;
  js->len = js->cap = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}
