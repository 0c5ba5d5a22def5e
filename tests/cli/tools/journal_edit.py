"""Edits a footprint journal as a disk fault, a bad copy or a second writer would, for the fault
tests. Records end in "\\tE\\t" + 8 hex digits of CRC-32C (Castagnoli) of the line before them.
Usage: journal_edit.py JOURNAL ACTION [ARG]
  digit RUN      change one digit of the first impact latitude of RUN's record (check not updated)
  flips N SEED   flip one random bit in N records (not making a newline)
  foreign RUN    append a valid record (check recomputed) of RUN built from the record of run 0
  second RUN     append a second, different, valid record of RUN (its wall time changed)
  replace RUN    replace RUN's record by a different, valid one (its wall time changed)"""
import random
import sys


def crc32c(data: bytes) -> int:
    crc = 0xFFFFFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ (0x82F63B78 if crc & 1 else 0)
    return crc ^ 0xFFFFFFFF


def sealed(fields):
    body = "\t".join(fields).encode()
    return body + b"\t%08x\n" % crc32c(body)


def main(path, action, *args):
    with open(path, "rb") as f:
        lines = f.read().split(b"\n")[:-1]
    header, records = lines[0], lines[1:]
    by_run = {int(r.split(b"\t")[1]): k for k, r in enumerate(records)}
    if action == "digit":
        k = by_run[int(args[0])]
        fields = records[k].split(b"\t")
        at = fields.index(b"I") + 5  # I, body, body_id, body_name, t, latitude
        digits = bytearray(fields[at])
        j = next(i for i in range(len(digits) - 1, 0, -1) if digits[i:i + 1].isdigit())
        digits[j] = ord("0") + (digits[j] - ord("0") + 1) % 10
        fields[at] = bytes(digits)
        records[k] = b"\t".join(fields)
    elif action == "flips":
        rng = random.Random(int(args[1]))
        for k in rng.sample(range(len(records)), int(args[0])):
            line = bytearray(records[k])
            while True:
                i, bit = rng.randrange(len(line)), rng.randrange(8)
                if line[i] ^ (1 << bit) != ord("\n"):
                    line[i] ^= 1 << bit
                    break
            records[k] = bytes(line)
    elif action in ("foreign", "second", "replace"):
        run = int(args[0])
        fields = records[by_run[0 if action == "foreign" else run]].decode().split("\t")[:-1]
        fields[1] = str(run)
        if action != "foreign":
            fields[14] = repr(float(fields[14]) + 1.0)  # the wall time: a different flight of the same run
        record = sealed(fields).rstrip(b"\n")
        if action == "replace":
            records[by_run[run]] = record
        else:
            records.append(record)
    else:
        sys.exit(f"unknown action {action}")
    with open(path, "wb") as f:
        f.write(b"\n".join([header] + records) + b"\n")


if __name__ == "__main__":
    main(*sys.argv[1:])
