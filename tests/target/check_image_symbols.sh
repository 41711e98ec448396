#!/usr/bin/env bash
# Fails if a linked firmware image contains heap, exception or (for the
# fixed-point image) soft-float symbols.
#   check_image_symbols.sh NM ELF [--allow-float]
set -euo pipefail
nm=${1:?usage: check_image_symbols.sh NM ELF [--allow-float]}
elf=${2:?usage: check_image_symbols.sh NM ELF [--allow-float]}
allow_float=${3:-}

forbidden='malloc|free|calloc|realloc|_sbrk|_sbrk_r|_malloc_r|_free_r|_Znwj|_Znaj|_ZdlPv[A-Za-z0-9_]*|_ZdaPv[A-Za-z0-9_]*'
forbidden+='|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__gxx_personality_v0|_Unwind_[A-Za-z_]+'
[ "$allow_float" = --allow-float ] || forbidden+='|__aeabi_[fd][A-Za-z0-9_]*'

# A missing or unreadable image fails (nm's error would otherwise read as "no hits").
syms=$("$nm" "$elf") || { echo "$elf: cannot read its symbols" >&2; exit 1; }
hits=$(awk '{print $NF}' <<<"$syms" | grep -Ex "$forbidden" || true)
if [ -n "$hits" ]; then
    echo "$elf links forbidden symbols:"
    echo "$hits" | sed 's/^/  /'
    exit 1
fi
echo "$elf: no heap, exception or soft-float symbols ($(wc -l <<<"$syms") symbols checked)"
