/*
** test_io_reliability.c - the input-reading classes of issue 13, each with
** its regression: text libfyaml would hang on is refused (located), only
** regular files are opened, numbers are finite, representable and
** physical, a broken override neither leaks nor blames the file, aliases
** work and a second document is refused, references resolve beside the
** file that holds them and are blamed at their own line, messages name the
** real key and line. Every call runs under an alarm: a hang fails the test.
*/
#define _POSIX_C_SOURCE 200809L
#include "hev_test.h"

#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "hevsim/check.h"
#include "hevsim/csv.h"
#include "hevsim/cycle.h"
#include "hevsim/hppc.h"
#include "hevsim/vehicle.h"
#include "io/cfg.h"

/* A scratch directory of this test under HEV_TEST_TMP (made once). */
static const char *scratch(void)
{
    static char dir[600];
    if (!dir[0]) {
        const char *base = getenv("HEV_TEST_TMP");
        snprintf(dir, sizeof dir, "%s/io_reliability", base ? base : "/tmp");
        char cmd[1300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
        if (system(cmd) != 0)
            fail_msg("cannot make %s", dir);
    }
    return dir;
}

static const char *in_scratch(const char *name, char *buf, size_t n)
{
    snprintf(buf, n, "%s/%s", scratch(), name);
    return buf;
}

/* Writes len bytes (may hold NUL) to scratch/name. */
static const char *write_bytes(const char *name, const char *bytes, size_t len, char *buf,
                               size_t n)
{
    in_scratch(name, buf, n);
    FILE *f = fopen(buf, "wb");
    if (!f || fwrite(bytes, 1, len, f) != len)
        fail_msg("cannot write %s", buf);
    fclose(f);
    return buf;
}

/* The text of a shipped file (malloc'd). */
static char *shipped_text(const char *rel)
{
    char path[700];
    snprintf(path, sizeof path, "%s/%s", HEV_DATA_DIR, rel);
    FILE *f = fopen(path, "rb");
    if (!f)
        fail_msg("cannot read %s", path);
    char *s = malloc(1 << 20);
    size_t n = fread(s, 1, (1 << 20) - 1, f);
    s[n] = '\0';
    fclose(f);
    return s;
}

/* text with the first `from` replaced by `to` (malloc'd; fails when absent). */
static char *replaced(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    if (!at)
        fail_msg("'%s' not in the text", from);
    size_t a = (size_t)(at - text), lf = strlen(from), lt = strlen(to), n = strlen(text);
    char *s = malloc(n - lf + lt + 1);
    memcpy(s, text, a);
    memcpy(s + a, to, lt);
    memcpy(s + a + lt, at + lf, n - a - lf + 1);
    return s;
}

/* The line (1-based) of the first occurrence of `what` in text. */
static int line_of(const char *text, const char *what)
{
    const char *at = strstr(text, what);
    if (!at)
        fail_msg("'%s' not in the text", what);
    int line = 1;
    for (const char *p = text; p < at; ++p)
        line += *p == '\n';
    return line;
}

/* err formatted must hold want; its status must be s (s != HEV_OK). */
static void expect(hev_status got, const hev_error *err, hev_status s, const char *want)
{
    char buf[1600];
    hev_error_format(err, buf, sizeof buf);
    if (got != s || !strstr(buf, want))
        fail_msg("status %s, message '%s'; expected %s with '%s'", hev_status_str(got), buf,
                 hev_status_str(s), want);
}

/* ---- 1. text libfyaml loops on --------------------------------------------- */

/* Checks len bytes as a file would be: must fail (parse) at line:col. */
static void refused_at(const char *bytes, size_t len, int line, int col, const char *want)
{
    hev_error err;
    alarm(20);
    hev_status s = hev_check_text("t.yaml", bytes, len, &err);
    alarm(0);
    char buf[1600];
    hev_error_format(&err, buf, sizeof buf);
    if (s != HEV_ERR_PARSE || err.line != line || err.column != col || !strstr(buf, want))
        fail_msg("'%s': %s %s; expected parse error at %d:%d with '%s'", bytes,
                 hev_status_str(s), buf, line, col, want);
}

static void directive_and_utf8_guard(void **state)
{
    (void)state;
    /* the 2-byte reproducer and the variants that looped in libfyaml 0.7.12 */
    refused_at("%\xff", 2, 1, 2, "byte 0xff is not valid UTF-8");
    refused_at("a: 1\n%\xff", 7, 2, 2, "not valid UTF-8");
    refused_at("---\n%\x80", 6, 2, 2, "byte 0x80");
    refused_at("%FOO x\xc3", 7, 1, 7, "byte 0xc3");           /* truncated */
    refused_at("%\xc0\x80", 3, 1, 2, "byte 0xc0");            /* overlong NUL */
    refused_at("%\xed\xa0\x80", 4, 1, 2, "byte 0xed");        /* a surrogate */
    refused_at("%\xf4\x90\x80\x80", 5, 1, 2, "byte 0xf4");    /* above U+10FFFF */
    refused_at("\xef\xbb\xbf%\xff", 5, 1, 5, "byte 0xff");    /* after a BOM */
    refused_at("kind: motor\nname: \xff\n", 19, 2, 7, "byte 0xff");
    /* directives: only well-formed %YAML and %TAG */
    refused_at("%FOO bar\nkind: motor\n", 21, 1, 1, "only '%YAML 1.x' and '%TAG");
    refused_at("%YAML\nkind: motor\n", 18, 1, 1, "YAML directive");
    refused_at("%TAG !x\n---\nkind: motor\n", 24, 1, 1, "YAML directive");
    refused_at("kind: motor\n%\n", 14, 2, 1, "YAML directive");
    /* NUL bytes and control characters are not text */
    refused_at("kind: motor\0name: x\n", 20, 1, 12, "NUL byte");
    refused_at("kind: motor\nname: a\x07\n", 20, 2, 8, "control character U+0007");
    /* every byte that is not UTF-8 on its own, after '%' and in a reserved
    ** directive's argument: refused, never a hang */
    for (int b = 0x80; b <= 0xff; ++b) {
        char t1[3] = {'%', (char)b, 0}, t2[6] = {'%', 'A', ' ', 'x', (char)b, 0};
        refused_at(t1, 2, 1, 2, "not valid UTF-8");
        refused_at(t2, 5, 1, 5, "not valid UTF-8");
    }
    /* what YAML allows still reads */
    hev_cfg c;
    hev_error err;
    assert_int_equal(hev_cfg_open_string(&c, "ok.yaml", "%YAML 1.2\n---\nkind: x\nname: \xc3\xa9\n",
                                         &err), HEV_OK);
    hev_cfg_close(&c);
    assert_int_equal(hev_cfg_open_string(&c, "ok.yaml",
                                         "%YAML 1.1 # a comment\n%TAG !e! tag:example.com,2000:\n"
                                         "---\nkind: x\n", &err), HEV_OK);
    hev_cfg_close(&c);
    assert_int_equal(hev_cfg_open_string(&c, "ok.yaml", "\xef\xbb\xbfkind: x\n", &err), HEV_OK);
    hev_cfg_close(&c);
}

/* The same guard for a component file a vehicle names and a --set value. */
static void guard_in_components_and_overrides(void **state)
{
    (void)state;
    char eng[700], veh[700];
    write_bytes("hang_engine.yaml", "%\xff", 2, eng, sizeof eng);
    char *v = shipped_text("vehicles/seed-series.yaml");
    char line[800];
    snprintf(line, sizeof line, "engine: %s\n", eng);
    char *t = replaced(v, "engine: ../engines/seed_diesel_1p8.yaml\n", line);
    write_bytes("hang_vehicle.yaml", t, strlen(t), veh, sizeof veh);
    hev_vehicle *x = NULL;
    hev_error err;
    alarm(20);
    hev_status s = hev_vehicle_load(veh, &x, &err);
    alarm(0);
    assert_null(x);
    expect(s, &err, HEV_ERR_PARSE, "hang_engine.yaml:1:2: byte 0xff is not valid UTF-8");
    const hev_override ov[] = {{"body.mass_kg", "%\xff"}, {"body.mass_kg", "%YAML 1.2"}};
    alarm(20);
    s = hev_vehicle_load_with("seed-series", &ov[0], 1, &x, &err);
    alarm(0);
    expect(s, &err, HEV_ERR_PARSE, "--set body.mass_kg=%\\xff: body.mass_kg: byte 2");
    s = hev_vehicle_load_with("seed-series", &ov[1], 1, &x, &err);
    expect(s, &err, HEV_ERR_PARSE, "a value cannot hold a YAML directive");
    /* the key path too (fuzz_set found libfyaml's lookup parses a key as YAML) */
    const hev_override kv[] = {{"%\xff", "1"}, {"body.%YAML", "1"}, {"body.", "1"}};
    for (int i = 0; i < 3; ++i) {
        alarm(20);
        s = hev_vehicle_load_with("seed-series", &kv[i], 1, &x, &err);
        alarm(0);
        expect(s, &err, HEV_ERR_KEY, "is not a key name");
    }
    expect(s, &err, HEV_ERR_KEY, "--set body.=1: body.: '' is not a key name");
    free(t);
    free(v);
}

/* ---- 2. only regular files are opened -------------------------------------- */

static void pipes_and_directories_are_refused(void **state)
{
    (void)state;
    char fifo[700], dir[700], vpath[700];
    in_scratch("pipe.csv", fifo, sizeof fifo);
    if (mkfifo(fifo, 0600) != 0)
        fail_msg("mkfifo %s", fifo);
    in_scratch("adir.yaml", dir, sizeof dir);
    mkdir(dir, 0700);
    hev_error err;
    alarm(20); /* a blocking open would hang here */
    expect(hev_check_file(fifo, &err), &err, HEV_ERR_IO, "not a regular file");
    expect(hev_check_file(dir, &err), &err, HEV_ERR_IO, "adir.yaml: cannot open: is a directory");
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    expect(hev_cycle_load(fifo, &cyc, &err), &err, HEV_ERR_IO, "not a regular file");
    expect(hev_cycle_load(dir, &cyc, &err), &err, HEV_ERR_IO, "is a directory");
    hev_hppc_record rec;
    expect(hev_hppc_record_load(fifo, &rec, &err), &err, HEV_ERR_IO, "not a regular file");
    hev_csv_table tab;
    expect(hev_csv_table_read(fifo, &tab, &err), &err, HEV_ERR_IO, "not a regular file");
    expect(hev_csv_table_read(dir, &tab, &err), &err, HEV_ERR_IO, "is a directory");
    /* a vehicle naming a pipe or a directory: refused at the reference */
    char *v = shipped_text("vehicles/seed-series.yaml");
    const char *eng = "engine: ../engines/seed_diesel_1p8.yaml\n";
    const int ln = line_of(v, eng);
    for (int k = 0; k < 2; ++k) {
        char line[800];
        snprintf(line, sizeof line, "engine: %s\n", k ? dir : fifo);
        char *t = replaced(v, eng, line);
        write_bytes("ref_vehicle.yaml", t, strlen(t), vpath, sizeof vpath);
        hev_vehicle *x = NULL;
        char want[800];
        snprintf(want, sizeof want, "ref_vehicle.yaml:%d:9: engine: ", ln);
        expect(hev_vehicle_load(vpath, &x, &err), &err, HEV_ERR_IO, want);
        expect(HEV_ERR_IO, &err, HEV_ERR_IO, k ? "is a directory" : "not a regular file");
        free(t);
    }
    alarm(0);
    free(v);
}

/* ---- 6. numbers ------------------------------------------------------------- */

/* The shipped engine with `from` replaced by `to`: check must fail at the
** line of `to` with want. */
static void engine_refused(const char *from, const char *to, const char *want)
{
    char *e = shipped_text("engines/seed_diesel_1p8.yaml");
    char *t = replaced(e, from, to);
    char path[700];
    write_bytes("num_engine.yaml", t, strlen(t), path, sizeof path);
    hev_error err;
    hev_status s = hev_check_file(path, &err);
    char buf[1600];
    hev_error_format(&err, buf, sizeof buf);
    if (s == HEV_OK || err.line != line_of(t, to) || !strstr(buf, want))
        fail_msg("%s -> %s: '%s' (status %s); expected line %d with '%s'", from, to, buf,
                 hev_status_str(s), line_of(t, to), want);
    free(t);
    free(e);
}

static void numbers_are_finite_and_physical(void **state)
{
    (void)state;
    const char *axis = "  speed_rpm: [600, 1000,";
    engine_refused(axis, "  speed_rpm: [-1e308, 1000,",
                   "max_torque.speed_rpm[0]: -1e+308 is outside the allowed range");
    engine_refused(axis, "  speed_rpm: [-5, 1000,", "max_torque.speed_rpm[0]: -5 is outside");
    engine_refused(axis, "  speed_rpm: [1e999, 1000,", "'1e999' is not a finite number");
    engine_refused(axis, "  speed_rpm: [1e-320, 1000,", "'1e-320' is too small");
    engine_refused(axis, "  speed_rpm: [600x, 1000,", "'600x' is not a number");
    engine_refused("idle_speed_rpm: 770", "idle_speed_rpm: 4.9e-324", "too small");
    engine_refused("idle_speed_rpm: 770", "idle_speed_rpm: 1e400", "not a finite number");
    engine_refused("idle_speed_rpm: 770", "idle_speed_rpm: 7e9", "outside the allowed range");
    /* the same classes in cycle, record and plot CSVs, located */
    struct {
        const char *text;
        int line, col;
        const char *want;
    } cyc[] = {
        {"time_s,speed_mps\n0,0\n1,1e-320\n", 3, 3, "speed: '1e-320' is too small"},
        {"time_s,speed_mps\n0,0\n1,1e999\n", 3, 3, "speed: '1e999' is not a finite number"},
        {"time_s,speed_mps\n0,0\n1e12,1\n", 3, 1, "time: time 1e+12 s is beyond"},
        {"time_s,speed_kmh\n0,0\n1,4e6\n", 3, 3, "speed: speed 4e+06 is above 1000 m/s"},
        {"time_s,speed_mps\n0,0\n1,2x\n", 3, 3, "speed: '2x' is not a number"},
    };
    for (size_t i = 0; i < sizeof cyc / sizeof cyc[0]; ++i) {
        hev_cycle c;
        memset(&c, 0, sizeof c);
        hev_error err;
        hev_status s = hev_cycle_parse("c.csv", cyc[i].text, &c, &err);
        hev_cycle_free(&c);
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        if (s == HEV_OK || err.line != cyc[i].line || err.column != cyc[i].col ||
            !strstr(buf, cyc[i].want))
            fail_msg("cycle %zu: '%s'; expected %d:%d '%s'", i, buf, cyc[i].line, cyc[i].col,
                     cyc[i].want);
    }
    hev_csv_table t;
    hev_error err;
    const char *tab = "a,b\n1,2\n3,1e-320\n";
    expect(hev_csv_table_parse("p.csv", tab, strlen(tab), &t, &err), &err, HEV_ERR_PARSE,
           "p.csv:3:3: b: '1e-320' is too small");
    char rec[700];
    const char *r = "time_s,current_a,voltage_v\n0,0,3.6\n1,1e-310,3.6\n";
    write_bytes("rec.csv", r, strlen(r), rec, sizeof rec);
    hev_hppc_record hr;
    expect(hev_hppc_record_load(rec, &hr, &err), &err, HEV_ERR_VALUE,
           "rec.csv:3:3: current_a: '1e-310' is too small");
}

/* ---- 8. a broken override does not leak ------------------------------------- */

static void broken_override_is_reported_without_leak(void **state)
{
    (void)state;
    const char *bad[] = {"[1", "{a: 1", "\"x", "1\n---\n2", "*m", "[1, [2, [3"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        const hev_override ov = {"body.mass_kg", bad[i]};
        hev_vehicle *v = NULL;
        hev_error err;
        hev_status s = hev_vehicle_load_with("seed-series", &ov, 1, &v, &err);
        assert_null(v);
        expect(s, &err, HEV_ERR_PARSE, "--set body.mass_kg=");
        expect(s, &err, HEV_ERR_PARSE, "is not a YAML value");
    }
    /* an empty value is not dropped: it is no number */
    const hev_override empty = {"body.mass_kg", ""};
    hev_vehicle *v = NULL;
    hev_error err;
    expect(hev_vehicle_load_with("seed-series", &empty, 1, &v, &err), &err, HEV_ERR_VALUE,
           "--set body.mass_kg=: body.mass_kg: '' is not a number");
}

/* ---- 9. YAML as users write it ---------------------------------------------- */

static void aliases_work_and_one_document(void **state)
{
    (void)state;
    char *v = shipped_text("vehicles/seed-series.yaml");
    char *a = replaced(v, "  max_torque_nm: 6000\n", "  max_torque_nm: *m\n");
    char *b = replaced(a, "body:\n", "body:\n  note: &m 5432\n");
    hev_vehicle *x = NULL, *ref = NULL;
    hev_error err;
    if (hev_vehicle_load_string("alias.yaml", b, HEV_DATA_DIR "/vehicles", &x, &err) != HEV_OK)
        fail_msg("alias.yaml: %s", err.message);
    assert_true(x->brakes.max_torque == 5432.0);
    hev_vehicle_free(x);
    /* an anchored mapping reads as the plain one */
    char *m = replaced(v, "brakes:\n  max_torque_nm: 6000\n", "brakes: &br\n  max_torque_nm: 6000\n");
    if (hev_vehicle_load_string("anchor.yaml", m, HEV_DATA_DIR "/vehicles", &x, &err) != HEV_OK)
        fail_msg("anchor.yaml: %s", err.message);
    assert_int_equal(hev_vehicle_load_by_name("seed-series", &ref, &err), HEV_OK);
    assert_true(x->brakes.max_torque == ref->brakes.max_torque);
    hev_vehicle_free(x);
    hev_vehicle_free(ref);
    /* a second document: refused at its start */
    size_t n = strlen(v);
    char *two = malloc(n + 64);
    snprintf(two, n + 64, "%s---\nkind: motor\n", v);
    expect(hev_check_text("two.yaml", two, strlen(two), &err), &err, HEV_ERR_PARSE,
           "a second YAML document starts here");
    assert_int_equal(err.line, line_of(two, "---\nkind: motor"));
    /* an alias bomb: a stated limit, not gigabytes */
    char bomb[2048];
    size_t k = (size_t)snprintf(bomb, sizeof bomb, "kind: motor\na0: &a0 [x, x, x, x, x, x, x, x]\n");
    for (int i = 1; i < 10; ++i)
        k += (size_t)snprintf(bomb + k, sizeof bomb - k,
                              "a%d: &a%d [*a%d, *a%d, *a%d, *a%d, *a%d, *a%d, *a%d, *a%d]\n", i, i,
                              i - 1, i - 1, i - 1, i - 1, i - 1, i - 1, i - 1, i - 1);
    alarm(20);
    expect(hev_check_text("bomb.yaml", bomb, k, &err), &err, HEV_ERR_RESOURCE,
           "aliases expand to more than");
    alarm(0);
    free(two);
    free(m);
    free(b);
    free(a);
    free(v);
}

/* ---- 10. paths ---------------------------------------------------------------- */

static void references_resolve_beside_their_file(void **state)
{
    (void)state;
    char tree[700], cmd[2000], path[800];
    in_scratch("tree", tree, sizeof tree);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && cp -r '%s' '%s'", tree, HEV_DATA_DIR, tree);
    assert_int_equal(system(cmd), 0);
    /* the copy's gearbox is broken: the copy's shift file must use it */
    snprintf(path, sizeof path, "%s/transmissions/at6.yaml", tree);
    char *g = shipped_text("transmissions/at6.yaml");
    char *gb = replaced(g, "ratios: [", "ratios: [9, ");
    FILE *f = fopen(path, "w");
    fputs(gb, f);
    fclose(f);
    hev_error err;
    snprintf(path, sizeof path, "%s/transmissions/shift_at6.yaml", tree);
    expect(hev_check_file(path, &err), &err, HEV_ERR_VALUE, tree);
    snprintf(path, sizeof path, "%s/vehicles/conventional.yaml", tree);
    hev_vehicle *v = NULL;
    expect(hev_vehicle_load(path, &v, &err), &err, HEV_ERR_VALUE, tree);
    /* the shipped tree is untouched by the copy */
    assert_int_equal(hev_check_file(HEV_DATA_DIR "/transmissions/shift_at6.yaml", &err), HEV_OK);
    /* engine: "" is an error at that line; a store of the wrong kind is
    ** blamed on the store: line, naming the kind found */
    char *s = shipped_text("vehicles/seed-series.yaml");
    const char *eng = "engine: ../engines/seed_diesel_1p8.yaml\n";
    const char *sto = "store: ../batteries/seed_table33.yaml\n";
    char *e1 = replaced(s, eng, "engine: \"\"\n");
    snprintf(path, sizeof path, "%s/vehicles/empty_ref.yaml", tree);
    f = fopen(path, "w");
    fputs(e1, f);
    fclose(f);
    char want[900];
    snprintf(want, sizeof want, "empty_ref.yaml:%d:", line_of(s, eng));
    expect(hev_vehicle_load(path, &v, &err), &err, HEV_ERR_VALUE, want);
    snprintf(want, sizeof want, "engine: an empty file name");
    expect(hev_vehicle_load(path, &v, &err), &err, HEV_ERR_VALUE, want);
    char *e2 = replaced(s, sto, "store: ../motors/prius_mg2.yaml\n");
    snprintf(path, sizeof path, "%s/vehicles/wrong_kind.yaml", tree);
    f = fopen(path, "w");
    fputs(e2, f);
    fclose(f);
    snprintf(want, sizeof want, "wrong_kind.yaml:%d:8: store: ", line_of(s, sto));
    expect(hev_check_file(path, &err), &err, HEV_ERR_VALUE, want);
    expect(HEV_ERR_VALUE, &err, HEV_ERR_VALUE,
           "prius_mg2.yaml is a file of kind 'motor'; 'store' needs kind battery or ultracap");
    free(e2);
    free(e1);
    free(s);
    free(gb);
    free(g);
}

static void current_directory_does_not_shadow_shipped_names(void **state)
{
    (void)state;
    char here[1024], dir[700];
    assert_non_null(getcwd(here, sizeof here));
    in_scratch("cwd", dir, sizeof dir);
    mkdir(dir, 0700);
    assert_int_equal(chdir(dir), 0);
    mkdir("seed-series", 0700);      /* a folder named like a shipped vehicle */
    mkdir("vehicles", 0700);         /* and a broken data tree */
    FILE *f = fopen("vehicles/bev.yaml", "w");
    fputs("kind: vehicle\narchitecture: nonsense\n", f);
    fclose(f);
    f = fopen("udds", "w");          /* a file named like a shipped cycle */
    fputs("not a cycle\n", f);
    fclose(f);
    hev_vehicle *v = NULL;
    hev_error err;
    hev_status s1 = hev_vehicle_load_by_name("seed-series", &v, &err);
    hev_vehicle_free(v);
    v = NULL;
    hev_status s2 = hev_vehicle_load_by_name("bev", &v, &err);
    hev_vehicle_free(v);
    v = NULL;
    hev_status s3 = hev_vehicle_load_by_name("./seed-series", &v, &err); /* a path: the folder */
    hev_cycle c;
    memset(&c, 0, sizeof c);
    hev_status s4 = hev_cycle_load("udds", &c, &err);
    hev_cycle_free(&c);
    assert_int_equal(chdir(here), 0);
    assert_int_equal(s1, HEV_OK);
    assert_int_equal(s2, HEV_OK);
    assert_int_equal(s3, HEV_ERR_IO);
    assert_int_equal(s4, HEV_OK);
}

/* ---- 11. located messages ----------------------------------------------------- */

static void messages_name_the_real_key_and_line(void **state)
{
    (void)state;
    /* a huge pack voltage: its key path and line, not an internal "cell [0][0]" */
    char *b = shipped_text("batteries/seed_table33.yaml");
    char *t = replaced(b, "[106.24,", "[1e300,");
    char path[700];
    write_bytes("huge_voc.yaml", t, strlen(t), path, sizeof path);
    hev_error err;
    char want[300];
    snprintf(want, sizeof want, "huge_voc.yaml:%d:", line_of(t, "1e300"));
    expect(hev_check_file(path, &err), &err, HEV_ERR_VALUE, want);
    expect(HEV_ERR_VALUE, &err, HEV_ERR_VALUE, "tables.v_oc_v[0]: 1e+300");
    /* a cross-field error of an overridden value is the override's */
    const hev_override ov = {"driveline.ratio", "3"};
    hev_vehicle *v = NULL;
    expect(hev_vehicle_load_with("power-split", &ov, 1, &v, &err), &err, HEV_ERR_VALUE,
           "--set driveline.ratio=3: driveline");
    assert_int_equal(err.line, 0);
    free(t);
    free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(directive_and_utf8_guard),
        cmocka_unit_test(guard_in_components_and_overrides),
        cmocka_unit_test(pipes_and_directories_are_refused),
        cmocka_unit_test(numbers_are_finite_and_physical),
        cmocka_unit_test(broken_override_is_reported_without_leak),
        cmocka_unit_test(aliases_work_and_one_document),
        cmocka_unit_test(references_resolve_beside_their_file),
        cmocka_unit_test(current_directory_does_not_shadow_shipped_names),
        cmocka_unit_test(messages_name_the_real_key_and_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
