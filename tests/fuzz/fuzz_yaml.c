/*
** fuzz_yaml.c - libFuzzer harness for the YAML loaders: any input is checked
** as `hevsim check` checks a file (hev_check_text), which dispatches on its
** `kind:` to the vehicle reader or any component reader. The text is named
** as a file in data/vehicles/, so its references (engine: ../engines/...)
** resolve to the shipped files and the readers go deep. The contract under
** test: never a crash, a hang, a leak or undefined behaviour, and every
** failure comes with a message. The same text is also read as a FASTSim 2
** vehicle YAML (hev_fs_parse, `hevsim import fastsim`): a file read holds a
** vehicle.
*/
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "hevsim/check.h"
#include "io/fastsim.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hev_error err;
    hev_status s = hev_check_text(HEV_DATA_DIR "/vehicles/fuzz.yaml", (const char *)data, size,
                                  &err);
    if (s != HEV_OK && (err.status != s || !err.message[0]))
        abort(); /* a failure without its message */
    hev_fs_file f;
    hev_error_clear(&err);
    if (hev_fs_parse("fuzz.yaml", (const char *)data, size, true, &f, &err) == HEV_OK) {
        if (f.n != 1)
            abort();
        hev_fs_file_free(&f);
    } else if (!err.message[0]) {
        abort();
    }
    return 0;
}
