# The examples, built with pkg-config against an installed nemamorph:
#   PKG_CONFIG_PATH=<prefix>/lib/pkgconfig make -C examples
# or out of tree:
#   PKG_CONFIG_PATH=<prefix>/lib/pkgconfig make -C <dir> -f $PWD/examples/Makefile
# The compile line of one program is
#   cc ex1.c $(pkg-config --cflags --libs nemamorph) -o ex1
SRCDIR  := $(dir $(abspath $(lastword $(MAKEFILE_LIST))))
CFLAGS  ?= -O2
NM_CFLAGS := $(shell pkg-config --cflags nemamorph)
NM_LIBS   := $(shell pkg-config --libs nemamorph)
EXAMPLES = ex1 ex2 ex3

all: $(EXAMPLES)

%: $(SRCDIR)%.c
	$(CC) $(CFLAGS) $(NM_CFLAGS) $(CPPFLAGS) $(LDFLAGS) $< $(NM_LIBS) $(LDLIBS) -o $@

clean:
	rm -f $(EXAMPLES)

.PHONY: all clean
