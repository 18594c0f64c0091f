/*
** cfg.h - private: reading component and vehicle files (YAML, libfyaml).
**
** Every getter reports failures as "file:line:col: key.path: what is wrong"
** through the hev_error given to hev_cfg_open(), and returns its status.
** A getter with required == false leaves *out untouched when the key is
** absent, so callers fill defaults first and then read.
** Values are read in the file's units and multiplied by `scale` to SI
** (e.g. HEV_RPM_TO_RADS for a key named speed_rpm); range bounds lo/hi are in
** the file's units.
*/
#ifndef HEVSIM_CFG_H
#define HEVSIM_CFG_H

#include <stdbool.h>
#include <stddef.h>

#include "hevsim/status.h"
#include "hevsim/table.h"

struct fy_document;
struct fy_node;
typedef struct fy_node hev_node;

/* At most this many hev_cfg_set overrides are remembered for messages. */
#define HEV_CFG_MAX_SETS 32

typedef struct hev_cfg {
    struct fy_document *doc;
    char path[512];
    char dir[512]; /* where the file's references are resolved (its folder) */
    hev_error *err;
    int n_set;                /* overrides applied (hev_cfg_set) */
    hev_node *set_node[HEV_CFG_MAX_SETS];
    char set_label[HEV_CFG_MAX_SETS][320]; /* "--set key=value" */
    char set_key[HEV_CFG_MAX_SETS][256];   /* its key path */
    /* overrides of the component files a vehicle file names ("engine.x"
    ** with `engine: FILE`), applied as each file is read (vehicle_io.c) */
    const struct hev_override *sub_ov;
    int n_sub_ov;
} hev_cfg;

/*
** Parses a YAML file: a regular file only (a directory, pipe or device is
** refused before any read), UTF-8 text with well-formed directives
** (yaml_guard.h), exactly one document, anchors and aliases expanded (at
** most HEV_CFG_MAX_NODES nodes: HEV_ERR_RESOURCE beyond). Syntax errors
** come with line and column. c->dir is the file's folder.
*/
hev_status hev_cfg_open(hev_cfg *c, const char *path, hev_error *err);
/* Parses YAML text held in memory the same way; `name` is used in messages
** (set c->dir afterwards when references should resolve elsewhere). */
hev_status hev_cfg_open_string(hev_cfg *c, const char *name, const char *text,
                               hev_error *err);
/* The same for len bytes that may hold NUL bytes (refused by the guard). */
hev_status hev_cfg_open_mem(hev_cfg *c, const char *name, const char *text, size_t len,
                            hev_error *err);
void hev_cfg_close(hev_cfg *c);

/* The document's root, which must be a mapping (else an error, NULL). */
hev_node *hev_cfg_root(hev_cfg *c);

/* Value under key in a mapping, or NULL if absent. */
hev_node *hev_cfg_get(hev_cfg *c, hev_node *map, const char *key);
/* Like hev_cfg_get but the value must be a mapping; required -> error if absent. */
hev_node *hev_cfg_map(hev_cfg *c, hev_node *map, const char *key, bool required);
bool hev_cfg_is_map(hev_node *n);
bool hev_cfg_is_seq(hev_node *n);
bool hev_cfg_is_scalar(hev_node *n);
int hev_cfg_seq_len(hev_node *n);
hev_node *hev_cfg_seq_at(hev_node *n, int i);

/* Records an error located at node n (or at its key when n is not a scalar). */
hev_status hev_cfg_error_at(hev_cfg *c, hev_node *n, hev_status s, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* The dotted key path of a node: "engine.fuel_map.z[3][2]". */
void hev_cfg_key_path(hev_node *n, char *buf, size_t size);
/* The node at a dotted key path ("driveline.ratio", "a.b[2]") under root,
** else its nearest existing ancestor under root, else NULL. */
hev_node *hev_cfg_node_at(hev_node *root, const char *key);

/* Scalars. */
hev_status hev_cfg_node_num(hev_cfg *c, hev_node *n, double *out);
hev_status hev_cfg_num(hev_cfg *c, hev_node *map, const char *key, double scale,
                       double lo, double hi, bool required, double *out);
hev_status hev_cfg_int(hev_cfg *c, hev_node *map, const char *key, long lo,
                       long hi, bool required, int *out);
hev_status hev_cfg_bool(hev_cfg *c, hev_node *map, const char *key, bool required,
                        bool *out);
hev_status hev_cfg_str(hev_cfg *c, hev_node *map, const char *key, char *buf,
                       size_t size, bool required);
/* A string that must be one of choices[] (NULL-terminated); *out = index. */
hev_status hev_cfg_enum(hev_cfg *c, hev_node *map, const char *key,
                        const char *const *choices, bool required, int *out);

/* A sequence of numbers. *n = count read; at most max. Each value *scale. */
hev_status hev_cfg_num_array(hev_cfg *c, hev_node *map, const char *key,
                             double scale, int max, bool required, double *out,
                             int *n);

/*
** A 1-D table stored as { <xkey>: [...], <ykey>: [...], out_of_range:
** clamp|extrapolate }. Axes are scaled to SI by xscale / yscale.
*/
hev_status hev_cfg_table1d(hev_cfg *c, hev_node *map, const char *key,
                           const char *xkey, double xscale, const char *ykey,
                           double yscale, bool required, hev_table1d *t);

/*
** A 2-D table stored as { <xkey>: [...], <ykey>: [...], <zkey>: [[...], ...],
** out_of_range: clamp|extrapolate (both axes) or x_out_of_range /
** y_out_of_range }. zkey holds one row per x breakpoint, each with one value
** per y breakpoint; a cell written as null (~) or "-" is infeasible.
*/
hev_status hev_cfg_table2d(hev_cfg *c, hev_node *map, const char *key,
                           const char *xkey, double xscale, const char *ykey,
                           double yscale, const char *zkey, double zscale,
                           bool required, hev_table2d *t);

/*
** Sets the value at a dotted key path ("body.mass_kg") of the open document
** to `yaml_value` (parsed as YAML: a number, a word, a [list]; guarded as a
** file's text is, one value, no directive). Intermediate keys must exist and
** be mappings; the last key is replaced or added. Errors fill err with
** "--set key=value" as the file and the key path as key; any later error at
** the new value (or inside it) is reported the same way, not in the file.
*/
hev_status hev_cfg_set(hev_cfg *c, const char *key_path, const char *yaml_value);
/* The same, the override shown in messages as "--set shown_key=value" (an
** override of a component file the vehicle names: key_path inside the
** component file, shown_key as the user wrote it, "engine.max_speed_rpm"). */
hev_status hev_cfg_set_as(hev_cfg *c, const char *key_path, const char *yaml_value,
                          const char *shown_key);
/* The mapping under key in map, added empty when absent (NULL when key
** holds something else or on allocation failure). Not an override. */
hev_node *hev_cfg_add_map(hev_cfg *c, hev_node *map, const char *key);

/* Every key of required[] (NULL-terminated) must be present in map. */
hev_status hev_cfg_require(hev_cfg *c, hev_node *map, const char *const *required);

/* Every key of map must be in allowed[] (NULL-terminated): catches typos. */
hev_status hev_cfg_check_keys(hev_cfg *c, hev_node *map, const char *const *allowed);

#endif /* HEVSIM_CFG_H */
