# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
# Shared by the smoke tests: make OpenFOAM's damBreak with a given froth
# entry, and read lagrangian fields.

# makeDamBreak DIR ENTRYFILE: copy damBreak to DIR; add the functions{} of
# ENTRYFILE to its controlDict; mesh and set fields.
makeDamBreak()
{
    local dir="$1" entry="$2"
    local source="${FOAM_TUTORIALS:?}/multiphase/interFoam/laminar/damBreak/damBreak"
    rm -rf "$dir"
    mkdir -p "$(dirname "$dir")"
    cp -r "$source" "$dir"
    chmod -R u+w "$dir"
    cp "$dir/0/alpha.water.orig" "$dir/0/alpha.water"
    cat "$entry" >> "$dir/system/controlDict"
    ( cd "$dir" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 )
}

# setEntry DIR KEY VALUE: set a controlDict entry
setEntry()
{
    foamDictionary -entry "$2" -set "$3" "$1/system/controlDict" > /dev/null
}
