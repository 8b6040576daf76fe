# Programs installed on the PATH by etc/bashrc: frothBench (benchmark), frothVerify (verification).
add_subdirectory(common)
add_subdirectory(frothBench)
add_subdirectory(frothVerify)
