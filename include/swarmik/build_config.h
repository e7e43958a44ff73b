/*
 * swarmik/build_config.h - the configuration a built libswarmik.a has.
 *
 * This copy, in the source tree, records none: compiling against the source
 * tree's include/ takes the precision and limits from -D flags and the
 * defaults in config.h.  Every build writes the real one, generated from
 * mk/build_config.h.in, to $(BUILD)/include/swarmik/build_config.h (ahead of
 * include/ on its -I path), and `make install` installs that one: a program
 * compiled against installed headers gets the library's precision and limits
 * with no -D flag, and a -D that contradicts them is a compile error.
 */
#ifndef SWARMIK_BUILD_CONFIG_H
#define SWARMIK_BUILD_CONFIG_H

#define SWARMIK_BUILD_CONFIGURED 0

#endif /* SWARMIK_BUILD_CONFIG_H */
