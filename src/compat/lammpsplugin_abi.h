/* -*- c++ -*- ----------------------------------------------------------
   granwave: the LAMMPS plugin ABI (the C structure and function types that
   LAMMPS's PLUGIN package passes to lammpsplugin_init). Debian does not ship
   lammpsplugin.h, so the binary interface is declared here.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LAMMPSPLUGIN_ABI_H
#define GRANWAVE_LAMMPSPLUGIN_ABI_H

extern "C" {

typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
typedef void (*lammpsplugin_initfunc)(void *, void *, void *);

void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
}

#endif
