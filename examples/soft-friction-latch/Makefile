# soft_friction_latch, a lamsa plugin, with make and pkg-config only:
#   make                 build soft_friction_latch.so
#   make install         install it into lamsa's plugin directory
#   make install DESTDIR=/tmp/stage    (staged)    PLUGINDIR=DIR   (elsewhere)
#   make clean
# For a lamsa installed elsewhere than /usr or /usr/local:
#   PKG_CONFIG_PATH=<prefix>/lib/<arch>/pkgconfig make
# CC, CFLAGS, CPPFLAGS and LDFLAGS are honoured; the flags a plugin needs
# (position-independent, shared, hidden symbols) are added to them.

PKG_CONFIG ?= pkg-config
CFLAGS ?= -std=c17 -O2 -Wall -Wextra -Wpedantic
INSTALL ?= install

ifeq ($(filter clean,$(MAKECMDGOALS)),)
ifneq ($(shell $(PKG_CONFIG) --exists lamsa-plugin && echo yes),yes)
$(error $(PKG_CONFIG) cannot find lamsa-plugin: install lamsa, or set PKG_CONFIG_PATH to the directory holding lamsa-plugin.pc)
endif
endif

LAMSA_CFLAGS := $(shell $(PKG_CONFIG) --cflags lamsa-plugin)
PLUGINDIR ?= $(shell $(PKG_CONFIG) --variable=plugindir lamsa-plugin)
PLUGIN_FLAGS = -fPIC -shared -fvisibility=hidden

PLUGIN = soft_friction_latch.so

all: $(PLUGIN)

$(PLUGIN): soft_friction_latch.c
	$(CC) $(CPPFLAGS) $(LAMSA_CFLAGS) $(CFLAGS) $(PLUGIN_FLAGS) $(LDFLAGS) -o $@ soft_friction_latch.c -lm

install: $(PLUGIN)
	$(INSTALL) -d '$(DESTDIR)$(PLUGINDIR)'
	$(INSTALL) -m 755 $(PLUGIN) '$(DESTDIR)$(PLUGINDIR)/$(PLUGIN)'

clean:
	rm -f $(PLUGIN)

.PHONY: all install clean
