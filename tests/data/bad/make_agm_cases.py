#!/usr/bin/env python3
"""Writes the damaged .agm files of this folder (agm_*.agm) from a map the library saves.

    python3 tests/data/bad/make_agm_cases.py build/tools/agm

runs `agm import ros_map_ok.yaml -o agm_ok.agm` (a 16 x 12 pixel ROS map as an N = 9 tree),
then writes one file per kind of damage. Files whose damage lies behind the checksum get
their CRC-32 recomputed, so that the reader's later checks (version, N, counts, structure)
are the ones that fire. Offsets follow the header layout in include/agm/io/agm_file.hpp;
run this again when that layout changes, then update cases.txt.
"""
import os
import struct
import subprocess
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = 139
VERSION, BRANCHING, MODE, DEPTH, FLAGS = 4, 6, 7, 8, 10
ROOT_X, RESOLUTION, ORIGIN_X, SIZE_X, MAX_NODES = 11, 19, 27, 43, 99
NODES, UNKNOWN, VALUES = 115, 123, 131


def with_crc(body):
    return body + struct.pack('<I', zlib.crc32(body) & 0xFFFFFFFF)


def patched(ok, offset, fmt, value):
    """'ok' with one header field replaced and the checksum recomputed."""
    body = bytearray(ok[:-4])
    struct.pack_into(fmt, body, offset, value)
    return with_crc(bytes(body))


def flipped(ok, offset, bit=0):
    data = bytearray(ok)
    data[offset] ^= 1 << bit
    return bytes(data)


def main():
    agm = os.path.abspath(sys.argv[1])  # The import below runs in this folder.
    ok_path = os.path.join(HERE, 'agm_ok.agm')
    subprocess.run([agm, 'import', 'ros_map_ok.yaml', '-o', 'agm_ok.agm'], cwd=HERE, check=True,
                   stdout=subprocess.DEVNULL)
    ok = open(ok_path, 'rb').read()
    nodes, unknown, values = struct.unpack_from('<QQQ', ok, NODES)
    value_at = HEADER + (nodes + 3) // 4 + (unknown + 7) // 8
    first_value = struct.unpack_from('<h', ok, value_at)[0]
    contradicting = bytearray(ok[:-4])
    struct.pack_into('<h', contradicting, value_at, -first_value)

    cases = {
        'agm_empty.agm': b'',
        'agm_truncated_header.agm': ok[:60],
        'agm_truncated_body.agm': ok[:-40],
        'agm_bit_flipped_structure.agm': flipped(ok, HEADER + 3, 2),
        'agm_bit_flipped_header.agm': flipped(ok, RESOLUTION + 3, 5),
        'agm_bit_flipped_crc.agm': flipped(ok, len(ok) - 2, 7),
        'agm_wrong_magic.agm': b'AGMX' + ok[4:],
        'agm_png_renamed.agm': b'\x89PNG\r\n\x1a\n' + bytes(8) + b'IHDR' + bytes(200),
        'agm_uniform_grid_magic.agm': b'AGMU' + ok[4:],
        'agm_future_version.agm': patched(ok, VERSION, '<H', 2),
        'agm_wrong_branching.agm': patched(ok, BRANCHING, '<B', 5),
        'agm_bad_mode.agm': patched(ok, MODE, '<B', 7),
        'agm_bad_flags.agm': patched(ok, FLAGS, '<B', 0x81),
        'agm_depth_past_limit.agm': patched(ok, DEPTH, '<B', 40),
        'agm_depth_too_shallow.agm': patched(ok, DEPTH, '<B', 1),
        'agm_nan_resolution.agm': patched(ok, RESOLUTION, '<d', float('nan')),
        'agm_negative_size.agm': patched(ok, SIZE_X, '<d', -0.8),
        'agm_huge_extent.agm': patched(ok, SIZE_X, '<d', 1e9),
        'agm_far_origin.agm': patched(ok, ORIGIN_X, '<d', 1e300),
        'agm_root_corner_overflow.agm': patched(ok, ROOT_X, '<i', 2**31 - 10),
        'agm_huge_node_count.agm': patched(ok, NODES, '<Q', 2**60 + 1),
        'agm_wrong_node_count.agm': patched(ok, NODES, '<Q', nodes - 9),
        'agm_node_budget.agm': patched(ok, MAX_NODES, '<Q', 10),
        'agm_value_count_too_large.agm': patched(ok, VALUES, '<Q', values + 1),
        'agm_value_contradicts_code.agm': with_crc(bytes(contradicting)),
        'agm_trailing_data.agm': ok + b'junk',
    }
    for name, data in cases.items():
        with open(os.path.join(HERE, name), 'wb') as out:
            out.write(data)
    print('wrote agm_ok.agm and', len(cases), 'damaged files')


if __name__ == '__main__':
    main()
