// The empty program of tests/bench/startup_and_diff.sh: built plain
// (bench_empty) and linked with sheen's libraries (bench_empty_linked), it
// gives the floor of a process's start-up and what the libraries add to it.
int main() { return 0; }
