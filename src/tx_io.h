/*
** tx_io.h - private: file loading shared by the transmission modules
** (planetary, torque converter, gearbox, shift, ECVT).
*/
#ifndef HEVSIM_TX_IO_H
#define HEVSIM_TX_IO_H

#include "cfg.h"
#include "hevsim/status.h"

/* Reads one definition from the mapping `map` into def (which holds defaults). */
typedef hev_status (*hev_tx_read_fn)(hev_cfg *c, hev_node *map, void *def);

/* Opens path (found through hev_find_data when not a path), checks `kind:`,
** reads into tmp (the caller's scratch copy, initialised from *def here) and
** copies it into def only on success. size is sizeof *def. */
hev_status hev_tx_load(const char *path, const char *kind, hev_tx_read_fn read, void *def,
                       void *tmp, size_t size, hev_error *err);

/* Turns a validate() error into a located cfg error: at the node of the key
** named by e->key inside map when present, else at map. */
hev_status hev_tx_validate_error(hev_cfg *c, hev_node *map, const hev_error *e);

#endif /* HEVSIM_TX_IO_H */
