/*
** version_text.h - the version as text for what hevsim writes (CSV comment
** lines, the man page): HEV_VERSION_STRING of include/hevsim/version.h when
** the tree has it, else the version of CMake's project() passed as
** HEV_PROJECT_VERSION.
*/
#ifndef HEVSIM_IO_VERSION_TEXT_H
#define HEVSIM_IO_VERSION_TEXT_H

#if defined(__has_include)
#  if __has_include("hevsim/version.h")
#    include "hevsim/version.h"
#  endif
#endif
#ifndef HEV_VERSION_STRING
#  ifdef HEV_PROJECT_VERSION
#    define HEV_VERSION_STRING HEV_PROJECT_VERSION
#  else
#    define HEV_VERSION_STRING "unknown"
#  endif
#endif

#endif /* HEVSIM_IO_VERSION_TEXT_H */
