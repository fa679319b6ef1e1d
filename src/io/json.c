/* A minimal streaming JSON writer: enough for one summary object per command. */
#include <math.h>

#include "nemamorph/private/io.h"

static void separator(NMJson *js)
{
  if (js->need_comma[js->depth]) fputc(',', js->fp);
  js->need_comma[js->depth] = 1;
}

static void quoted(FILE *fp, const char *s)
{
  fputc('"', fp);
  for (; *s; s++) {
    const unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') fprintf(fp, "\\%c", c);
    else if (c < 0x20) fprintf(fp, "\\u%04x", c);
    else fputc(c, fp);
  }
  fputc('"', fp);
}

static void key(NMJson *js, const char *k)
{
  separator(js);
  if (k) {
    quoted(js->fp, k);
    fputc(':', js->fp);
  }
}

void nm_json_begin(NMJson *js, FILE *fp)
{
  js->fp            = fp;
  js->depth         = 0;
  js->need_comma[0] = 0;
  fputc('{', fp);
}

void nm_json_open(NMJson *js, const char *k, char bracket)
{
  key(js, k);
  fputc(bracket, js->fp);
  js->depth++;
  js->need_comma[js->depth] = 0;
}

void nm_json_close(NMJson *js, char bracket)
{
  fputc(bracket, js->fp);
  js->depth--;
}

/* Non-finite numbers have no JSON form: they are written as null. */
void nm_json_real(NMJson *js, const char *k, double value)
{
  key(js, k);
  if (isfinite(value)) fprintf(js->fp, "%.17g", value);
  else fputs("null", js->fp);
}

void nm_json_int(NMJson *js, const char *k, long value)
{
  key(js, k);
  fprintf(js->fp, "%ld", value);
}

void nm_json_bool(NMJson *js, const char *k, int value)
{
  key(js, k);
  fputs(value ? "true" : "false", js->fp);
}

void nm_json_string(NMJson *js, const char *k, const char *value)
{
  key(js, k);
  quoted(js->fp, value);
}

void nm_json_end(NMJson *js)
{
  fputs("}\n", js->fp);
  fflush(js->fp);
}
