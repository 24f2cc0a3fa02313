// Linked into every executable of a SHELLFRAG_SANITIZE build: the sanitizer options built in,
// so that ctest, scripts/test.sh and a hand-run binary all behave the same without any
// environment variables.
extern "C" {

// libhdf5 1.10 leaks a small internal buffer when H5Fopen fails on a corrupt superblock
// (Hdf5Damage.CorruptBytesAreRejectedCleanly: 56 bytes, one object). Its stack ends inside
// libhdf5, with no caller frames even with slow unwinding, so the suppression has to name the
// library. Our own HDF5 handles are checked directly instead: H5.NoHandleOutlivesItsOwner
// counts every open HDF5 identifier before and after writes, reads and failed reads.
const char* __lsan_default_suppressions() { return "leak:libhdf5_serial.so\n"; }

const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

}  // extern "C"
