# Programs installed on the PATH by etc/bashrc: frothBench (benchmark), frothVerify (verification),
# frothFuzz (the geometry core on adversarial inputs).
add_subdirectory(common)
add_subdirectory(frothBench)
add_subdirectory(frothVerify)
add_subdirectory(frothFuzz)
