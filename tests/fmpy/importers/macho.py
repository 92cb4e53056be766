"""A small Mach-O reader for the checks of the macOS binaries, written for this project's tests
from Apple's published layouts (<mach-o/loader.h>, <mach-o/fat.h>, <mach-o/nlist.h> and the
code-signing blob formats): it reads what a loader and Gatekeeper would look at, namely the
universal (fat) header, each slice's header and load commands, its exports (export trie and
symbol table), the dylibs it links, its minimum OS version and its embedded code signature,
whose page hashes it recomputes.

It needs nothing outside the standard library, so the tests check the macOS binaries on
Linux, where no macOS tool runs.

Conventions: the fat header and the code-signing blobs are big-endian, a slice's header and
load commands are in the slice's byte order (little-endian for x86_64 and arm64)."""

from __future__ import annotations

import hashlib
import itertools
import struct
from dataclasses import dataclass, field

FAT_MAGIC = 0xCAFEBABE
FAT_MAGIC_64 = 0xCAFEBABF
MH_MAGIC_64 = 0xFEEDFACF

CPU_ARCH_ABI64 = 0x01000000
CPU_TYPE_X86_64 = 7 | CPU_ARCH_ABI64
CPU_TYPE_ARM64 = 12 | CPU_ARCH_ABI64
CPU_NAMES = {CPU_TYPE_X86_64: "x86_64", CPU_TYPE_ARM64: "arm64"}
# the top byte of cpusubtype carries capability bits (e.g. pointer authentication on arm64e)
CPU_SUBTYPE_MASK = 0xFF000000

MH_DYLIB = 6

LC_REQ_DYLD = 0x80000000
LC_SYMTAB = 0x2
LC_LOAD_DYLIB = 0xC
LC_ID_DYLIB = 0xD
LC_LOAD_WEAK_DYLIB = 0x18 | LC_REQ_DYLD
LC_REEXPORT_DYLIB = 0x1F | LC_REQ_DYLD
LC_LAZY_LOAD_DYLIB = 0x20
LC_LOAD_UPWARD_DYLIB = 0x23 | LC_REQ_DYLD
LC_CODE_SIGNATURE = 0x1D
LC_VERSION_MIN_MACOSX = 0x24
LC_DYLD_INFO = 0x22
LC_DYLD_INFO_ONLY = 0x22 | LC_REQ_DYLD
LC_BUILD_VERSION = 0x32
LC_DYLD_EXPORTS_TRIE = 0x33 | LC_REQ_DYLD
# every command that makes dyld load another image, not only LC_LOAD_DYLIB
DYLIB_LINKING_COMMANDS = {
    LC_LOAD_DYLIB: "LC_LOAD_DYLIB",
    LC_LOAD_WEAK_DYLIB: "LC_LOAD_WEAK_DYLIB",
    LC_REEXPORT_DYLIB: "LC_REEXPORT_DYLIB",
    LC_LAZY_LOAD_DYLIB: "LC_LAZY_LOAD_DYLIB",
    LC_LOAD_UPWARD_DYLIB: "LC_LOAD_UPWARD_DYLIB",
}

PLATFORM_MACOS = 1

# nlist_64.n_type
N_STAB = 0xE0
N_TYPE = 0x0E
N_EXT = 0x01
N_SECT = 0x0E

# export trie terminal flags
EXPORT_SYMBOL_FLAGS_REEXPORT = 0x08
EXPORT_SYMBOL_FLAGS_STUB_AND_RESOLVER = 0x10

# code signing (big-endian blobs)
CSMAGIC_EMBEDDED_SIGNATURE = 0xFADE0CC0
CSMAGIC_CODEDIRECTORY = 0xFADE0C02
CSSLOT_CODEDIRECTORY = 0
CSSLOT_ALTERNATE_CODEDIRECTORIES = 0x1000
CSSLOT_ALTERNATE_CODEDIRECTORY_LIMIT = 5
CS_ADHOC = 0x2
HASH_TYPES = {1: ("sha1", 20), 2: ("sha256", 32), 3: ("sha256", 20), 4: ("sha384", 48)}
CS_SUPPORTSCODELIMIT64 = 0x20300


class MachOError(ValueError):
    """The bytes are not the well-formed Mach-O that the reader expects."""


def _unpack(fmt: str, data: bytes, offset: int) -> tuple:
    end = offset + struct.calcsize(fmt)
    if offset < 0 or end > len(data):
        raise MachOError(f"{struct.calcsize(fmt)} bytes at {offset:#x} run past the end ({len(data):#x})")
    return struct.unpack_from(fmt, data, offset)


def _c_string(data: bytes, offset: int, end: int | None = None) -> str:
    end = len(data) if end is None else min(end, len(data))
    if not 0 <= offset < end:
        raise MachOError(f"string at {offset:#x} is outside its table")
    stop = data.find(b"\0", offset, end)
    if stop < 0:
        raise MachOError(f"string at {offset:#x} is not terminated")
    return data[offset:stop].decode("utf-8")


def _uleb128(data: bytes, offset: int) -> tuple[int, int]:
    """The value and the offset just past it."""
    value = shift = 0
    while True:
        if offset >= len(data):
            raise MachOError("ULEB128 runs past the end of its table")
        byte = data[offset]
        offset += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if not byte & 0x80:
            return value, offset


def version_text(encoded: int) -> str:
    """X.Y.Z nibbles as packed by the linker: xxxx.yy.zz, the patch left off when 0."""
    major, minor, patch = encoded >> 16, (encoded >> 8) & 0xFF, encoded & 0xFF
    return f"{major}.{minor}.{patch}" if patch else f"{major}.{minor}"


@dataclass
class FatSlice:
    cputype: int
    cpusubtype: int
    offset: int
    size: int
    align: int

    @property
    def architecture(self) -> str:
        return CPU_NAMES.get(self.cputype, f"cputype {self.cputype:#x}")


def fat_slices(data: bytes) -> list[FatSlice]:
    """The slices a universal binary's fat header lists, checked to lie inside the file,
    aligned as they say and apart from each other."""
    magic, count = _unpack(">II", data, 0)
    if magic not in (FAT_MAGIC, FAT_MAGIC_64):
        raise MachOError(f"magic {magic:#010x} is not a universal binary's")
    entry, size = (">iiQQII", 32) if magic == FAT_MAGIC_64 else (">iiIII", 20)
    slices = []
    for index in range(count):
        cputype, cpusubtype, offset, length, align, *_ = _unpack(entry, data, 8 + index * size)
        piece = FatSlice(cputype & 0xFFFFFFFF, cpusubtype & 0xFFFFFFFF, offset, length, align)
        if offset + length > len(data):
            raise MachOError(f"slice {piece.architecture} runs past the end of the file")
        if align > 31 or offset % (1 << align):
            raise MachOError(f"slice {piece.architecture} at {offset:#x} is not aligned to 2^{align}")
        slices.append(piece)
    ordered = sorted(slices, key=lambda s: s.offset)
    for first, second in itertools.pairwise(ordered):
        if first.offset + first.size > second.offset:
            raise MachOError(f"slices {first.architecture} and {second.architecture} overlap")
    return slices


@dataclass
class LoadCommand:
    cmd: int
    offset: int  # from the start of the slice
    size: int


@dataclass
class CodeDirectory:
    slot: int
    version: int
    flags: int
    identifier: str
    hash_name: str
    hash_size: int
    page_size: int  # 0: the whole of the code is one page
    code_limit: int
    special_slots: list[bytes]  # special_slots[n - 1] is slot -n
    code_slots: list[bytes]
    blob: bytes


@dataclass
class CodeSignature:
    offset: int
    size: int
    blobs: dict[int, bytes]  # slot type -> the blob, magic and length included
    code_directories: list[CodeDirectory]


@dataclass
class Slice:
    """One thin Mach-O image: a whole file, or one slice of a universal binary."""

    data: bytes
    cputype: int
    cpusubtype: int
    filetype: int
    flags: int
    commands: list[LoadCommand] = field(default_factory=list)

    @property
    def architecture(self) -> str:
        return CPU_NAMES.get(self.cputype, f"cputype {self.cputype:#x}")

    def _commands(self, cmd: int) -> list[LoadCommand]:
        return [c for c in self.commands if c.cmd == cmd]

    def _only(self, cmd: int) -> LoadCommand | None:
        found = self._commands(cmd)
        if len(found) > 1:
            raise MachOError(f"{len(found)} load commands {cmd:#x} where at most one belongs")
        return found[0] if found else None

    def linked_dylibs(self) -> list[tuple[str, str]]:
        """(command name, install name) of every dylib that the image makes dyld load."""
        linked = []
        for command in self.commands:
            if command.cmd in DYLIB_LINKING_COMMANDS:
                (name_offset,) = _unpack("<I", self.data, command.offset + 8)
                name = _c_string(self.data, command.offset + name_offset, command.offset + command.size)
                linked.append((DYLIB_LINKING_COMMANDS[command.cmd], name))
        return linked

    def install_name(self) -> str | None:
        command = self._only(LC_ID_DYLIB)
        if command is None:
            return None
        (name_offset,) = _unpack("<I", self.data, command.offset + 8)
        return _c_string(self.data, command.offset + name_offset, command.offset + command.size)

    def minimum_os(self) -> list[tuple[str, str]]:
        """(where it is declared, X.Y) for every minimum OS version the image declares."""
        found = []
        for command in self._commands(LC_BUILD_VERSION):
            platform, minos = _unpack("<II", self.data, command.offset + 8)
            where = "LC_BUILD_VERSION" + ("" if platform == PLATFORM_MACOS else f" (platform {platform})")
            found.append((where, version_text(minos)))
        for command in self._commands(LC_VERSION_MIN_MACOSX):
            (version,) = _unpack("<I", self.data, command.offset + 8)
            found.append(("LC_VERSION_MIN_MACOSX", version_text(version)))
        return found

    def trie_exports(self) -> dict[str, int]:
        """Exported name -> flags, from the export trie of LC_DYLD_EXPORTS_TRIE or of
        LC_DYLD_INFO(_ONLY), whichever the linker wrote."""
        command = self._only(LC_DYLD_EXPORTS_TRIE)
        if command is not None:
            offset, size = _unpack("<II", self.data, command.offset + 8)
        else:
            command = self._only(LC_DYLD_INFO_ONLY) or self._only(LC_DYLD_INFO)
            if command is None:
                raise MachOError("no export trie: neither LC_DYLD_EXPORTS_TRIE nor LC_DYLD_INFO")
            offset, size = _unpack("<II", self.data, command.offset + 8 + 32)
        if offset + size > len(self.data):
            raise MachOError("the export trie runs past the end of the slice")
        return _walk_trie(self.data[offset:offset + size])

    def symbol_table_exports(self) -> set[str]:
        """External symbols defined in a section: what nm -g --defined-only lists."""
        command = self._only(LC_SYMTAB)
        if command is None:
            raise MachOError("no LC_SYMTAB")
        symoff, nsyms, stroff, strsize = _unpack("<IIII", self.data, command.offset + 8)
        strings = self.data[stroff:stroff + strsize]
        if len(strings) != strsize:
            raise MachOError("the string table runs past the end of the slice")
        names = set()
        for index in range(nsyms):
            strx, n_type, _sect, _desc, _value = _unpack("<IBBHQ", self.data, symoff + 16 * index)
            if not n_type & N_STAB and n_type & N_EXT and n_type & N_TYPE == N_SECT:
                names.add(_c_string(strings, strx))
        return names

    def code_signature(self) -> CodeSignature | None:
        command = self._only(LC_CODE_SIGNATURE)
        if command is None:
            return None
        offset, size = _unpack("<II", self.data, command.offset + 8)
        if offset + size > len(self.data):
            raise MachOError("the code signature runs past the end of the slice")
        return _read_superblob(self.data[offset:offset + size], offset)


def read_slice(data: bytes) -> Slice:
    """A thin 64-bit little-endian image (the only kind the x86_64 and arm64 slices are)."""
    magic, cputype, cpusubtype, filetype, ncmds, sizeofcmds, flags, _reserved = _unpack("<IiiIIIII", data, 0)
    if magic != MH_MAGIC_64:
        raise MachOError(f"magic {magic:#010x} is not a 64-bit little-endian Mach-O")
    image = Slice(data, cputype & 0xFFFFFFFF, cpusubtype & 0xFFFFFFFF, filetype, flags)
    offset, end = 32, 32 + sizeofcmds
    if end > len(data):
        raise MachOError("the load commands run past the end of the slice")
    for _ in range(ncmds):
        cmd, size = _unpack("<II", data, offset)
        if size < 8 or size % 8 or offset + size > end:
            raise MachOError(f"load command {cmd:#x} at {offset:#x} has a bad size {size}")
        image.commands.append(LoadCommand(cmd, offset, size))
        offset += size
    if offset != end:
        raise MachOError(f"the load commands take {offset - 32} bytes, the header says {sizeofcmds}")
    return image


def read_universal(data: bytes) -> dict[str, Slice]:
    """Architecture name -> slice, for each slice that a universal binary lists."""
    slices = {}
    for piece in fat_slices(data):
        if piece.architecture in slices:
            raise MachOError(f"two {piece.architecture} slices")
        image = read_slice(data[piece.offset:piece.offset + piece.size])
        if (image.cputype, image.cpusubtype) != (piece.cputype, piece.cpusubtype):
            raise MachOError(f"the fat header says {piece.architecture}, the slice's header disagrees")
        slices[piece.architecture] = image
    return slices


def _walk_trie(trie: bytes) -> dict[str, int]:
    exports: dict[str, int] = {}
    seen: set[int] = set()
    pending = [(0, "")]
    while pending:
        node, prefix = pending.pop()
        if node in seen:
            raise MachOError(f"the export trie visits node {node:#x} twice")
        seen.add(node)
        terminal_size, cursor = _uleb128(trie, node)
        if terminal_size:
            flags, _ = _uleb128(trie, cursor)
            exports[prefix] = flags
        cursor += terminal_size
        if cursor >= len(trie):
            raise MachOError(f"export trie node {node:#x} has no child count")
        children = trie[cursor]
        cursor += 1
        for _ in range(children):
            label = _c_string(trie, cursor)
            cursor += len(label.encode()) + 1
            child, cursor = _uleb128(trie, cursor)
            if child >= len(trie):
                raise MachOError(f"export trie edge {prefix + label!r} points past the trie")
            pending.append((child, prefix + label))
    return exports


def _read_superblob(blob: bytes, offset: int) -> CodeSignature:
    magic, length, count = _unpack(">III", blob, 0)
    if magic != CSMAGIC_EMBEDDED_SIGNATURE:
        raise MachOError(f"code signature magic {magic:#010x} is not an embedded signature's")
    if length > len(blob):
        raise MachOError("the signature superblob is longer than LC_CODE_SIGNATURE's data")
    blobs = {}
    for index in range(count):
        slot, at = _unpack(">II", blob, 12 + 8 * index)
        _magic, size = _unpack(">II", blob, at)
        if at + size > length:
            raise MachOError(f"signature blob {slot:#x} runs past the superblob")
        blobs[slot] = blob[at:at + size]
    # the primary CodeDirectory, and alternates (e.g. SHA-256 beside a SHA-1 primary)
    alternates = range(CSSLOT_ALTERNATE_CODEDIRECTORIES,
                       CSSLOT_ALTERNATE_CODEDIRECTORIES + CSSLOT_ALTERNATE_CODEDIRECTORY_LIMIT)
    directories = [_read_code_directory(slot, blobs[slot])
                   for slot in sorted(blobs) if slot == CSSLOT_CODEDIRECTORY or slot in alternates]
    return CodeSignature(offset, len(blob), blobs, directories)


def _read_code_directory(slot: int, blob: bytes) -> CodeDirectory:
    (magic, length, version, flags, hash_offset, ident_offset, special, code_slots, code_limit,
     hash_size, hash_type, _platform, page_log2, _spare) = _unpack(">IIIIIIIIIBBBBI", blob, 0)
    if magic != CSMAGIC_CODEDIRECTORY:
        raise MachOError(f"blob in slot {slot:#x} is not a CodeDirectory (magic {magic:#010x})")
    if hash_type not in HASH_TYPES or HASH_TYPES[hash_type][1] != hash_size:
        raise MachOError(f"CodeDirectory hash type {hash_type} with {hash_size}-byte hashes is unknown")
    if version >= CS_SUPPORTSCODELIMIT64:
        # spare3 (u32) then codeLimit64 (u64) follow scatterOffset and teamOffset
        (limit64,) = _unpack(">Q", blob, 52 + 4)
        code_limit = limit64 or code_limit
    start, end = hash_offset - special * hash_size, hash_offset + code_slots * hash_size
    if start < 0 or end > length:
        raise MachOError("the CodeDirectory's hash slots run outside it")

    def hash_at(index: int) -> bytes:
        return blob[hash_offset + index * hash_size:hash_offset + (index + 1) * hash_size]

    return CodeDirectory(
        slot=slot,
        version=version,
        flags=flags,
        identifier=_c_string(blob, ident_offset, length),
        hash_name=HASH_TYPES[hash_type][0],
        hash_size=hash_size,
        page_size=1 << page_log2 if page_log2 else 0,
        code_limit=code_limit,
        special_slots=[hash_at(-n) for n in range(1, special + 1)],
        code_slots=[hash_at(i) for i in range(code_slots)],
        blob=blob[:length],
    )


def _digest(directory: CodeDirectory, data: bytes) -> bytes:
    return hashlib.new(directory.hash_name, data).digest()[:directory.hash_size]


def signature_problems(image: Slice) -> list[str]:
    """Everything that keeps the slice's embedded signature from verifying, found by
    recomputing each CodeDirectory's page hashes and special-slot hashes; [] when it is a
    valid signature. It does not judge a CMS signature (slot 0x10000), which ad-hoc
    signatures do not carry."""
    signature = image.code_signature()
    if signature is None:
        return ["no LC_CODE_SIGNATURE"]
    if not signature.code_directories:
        return ["the signature holds no CodeDirectory"]
    problems = []
    for directory in signature.code_directories:
        where = f"CodeDirectory in slot {directory.slot:#x} ({directory.hash_name})"
        # the signature covers every byte before itself, so that nothing can be slipped in
        if directory.code_limit != signature.offset:
            problems.append(f"{where}: codeLimit {directory.code_limit:#x} is not the signature's offset "
                            f"{signature.offset:#x}")
        page = directory.page_size or directory.code_limit
        pages = -(-directory.code_limit // page) if page else 0
        if len(directory.code_slots) != pages:
            problems.append(f"{where}: {len(directory.code_slots)} page hashes for {pages} pages")
        for index, recorded in enumerate(directory.code_slots):
            chunk = image.data[index * page:min((index + 1) * page, directory.code_limit)]
            if _digest(directory, chunk) != recorded:
                problems.append(f"{where}: page {index} (at {index * page:#x}) does not match its hash")
        for number, recorded in enumerate(directory.special_slots, start=1):
            # slot -n holds the hash of the superblob's blob of type n, or zeros when absent
            blob = signature.blobs.get(number)
            expected = _digest(directory, blob) if blob is not None else bytes(directory.hash_size)
            if recorded != expected:
                problems.append(f"{where}: special slot -{number} does not match")
    return problems
