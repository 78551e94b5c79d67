#!/bin/bash
# A stand-in for grainczm that crashes (SIGSEGV) on every input: the fuzzer
# must report it (cli.fuzz_reports_a_crash).
kill -SEGV $$
