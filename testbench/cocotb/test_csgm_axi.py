"""cocotb test of csgm_axi_top with cocotbext-axi's bus models (docs/integration.md, "cocotb"):
one frame of a real pair, configured only through the AXI4-Lite master, streamed through the
AXI4-Stream source and sink with random pauses on both, compared on every pixel with the maps the
`csgm` command wrote for the same pair (the streaming C++ model): the disparity word (tdata), the
unfilled word (tuser[16:1]) and the confidence (tuser[24:17]).  Run by run_cocotb.sh (CTest
Cocotb.small), which writes the model's maps first.

Environment: CSGM_COCOTB_MODEL_DIR (the `csgm run` folder: left.png, right.png, disparity.pfm,
disparity_unfilled.pfm, confidence.png, run.json), CSGM_COCOTB_SEED (pause seed, default 1).
"""
import json
import os
import random
import struct
import zlib

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge, with_timeout
from cocotb.utils import get_sim_time
from cocotbext.axi import (AxiLiteBus, AxiLiteMaster, AxiStreamBus, AxiStreamFrame, AxiStreamSink,
                           AxiStreamSource)

# register offsets (docs/integration_regs.md, generated from rtl/regs/csgm_regs.rdl)
REG = dict(ID=0x00, CFG_ID0=0x08, CTRL=0x20, STATUS=0x24, IRQ_STATUS=0x28, IRQ_ENABLE=0x2C,
           FRAMES_DONE=0x30, FRAMES_SEEN=0x34, LAST_CYCLES=0x38, WIDTH=0x40, HEIGHT=0x44,
           NUM_DISP=0x48, P1=0x4C, P2=0x50, UNIQUENESS=0x54, LR_TOL=0x58, OPTIONS=0x5C)
INVALID = 0xFFFF


def read_png_gray8(path):
    """An 8-bit greyscale, RGB or RGBA non-interlaced PNG (what `csgm run` writes) as rows of grey
    values; colour as the csgm command converts it (docs/cli.md): Y = (77 R + 150 G + 29 B + 128) >> 8."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, w, h, bpp = 8, b"", 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            bpp = {0: 1, 2: 3, 6: 4}.get(ctype, 0)
            if depth != 8 or not bpp or interlace:
                raise ValueError(f"{path}: depth {depth} colour type {ctype} interlace {interlace}, need 8-bit grey/RGB(A)")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif f != 0:
                raise ValueError(f"{path}: PNG filter {f}")
        if bpp == 1:
            rows.append(list(line))
        else:
            rows.append([(77 * line[x * bpp] + 150 * line[x * bpp + 1] + 29 * line[x * bpp + 2] + 128) >> 8
                         for x in range(w)])
        prev = line
    return rows


def read_pfm_words(path):
    """A `csgm run` PFM (word / 16 px, +inf invalid, rows bottom to top) as rows of s11 words."""
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 3)
    if parts[0] != b"Pf":
        raise ValueError(f"{path}: not a grey PFM")
    w, h = map(int, parts[1].split())
    scale = float(parts[2])
    fmt = "<" if scale < 0 else ">"
    vals = struct.unpack(f"{fmt}{w * h}f", parts[3][:4 * w * h])
    rows = []
    for y in range(h):
        r = vals[(h - 1 - y) * w:(h - y) * w]
        rows.append([INVALID if v == float("inf") else int(round(v * 16)) for v in r])
    return rows


async def hold_rule(dut, clock, name, valid, ready, payload, errors):
    """The AXI rule on the core's outgoing channels: once VALID is up it stays up, with the same
    payload, until the handshake.  Violations are collected in errors (checked by the test)."""
    held = None
    while True:
        await RisingEdge(clock)
        v, r = int(valid.value), int(ready.value)
        now = tuple(int(p.value) for p in payload)
        if held is not None and (not v or now != held):
            errors.append(f"{name}: VALID dropped or payload changed before the handshake at {get_sim_time('ns')} ns")
        held = now if (v and not r) else None


@cocotb.test()
async def frame_matches_model(dut):
    model_dir = os.environ["CSGM_COCOTB_MODEL_DIR"]
    seed = int(os.environ.get("CSGM_COCOTB_SEED", "1"))
    rng = random.Random(seed)
    with open(os.path.join(model_dir, "run.json"), encoding="utf-8") as f:
        run = json.load(f)
    rt = run["runtime"]
    left = read_png_gray8(os.path.join(model_dir, "left.png"))
    right = read_png_gray8(os.path.join(model_dir, "right.png"))
    h, w = len(left), len(left[0])
    want = {
        "disparity": read_pfm_words(os.path.join(model_dir, "disparity.pfm")),
        "unfilled": read_pfm_words(os.path.join(model_dir, "disparity_unfilled.pfm")),
        "confidence": read_png_gray8(os.path.join(model_dir, "confidence.png")),
    }

    cocotb.start_soon(Clock(dut.clk_i, 10, units="ns").start())
    dut.rst_ni.value = 0
    dut.s_axis_tvalid.value = 0
    dut.m_axis_tready.value = 0
    axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk_i, dut.rst_ni, reset_active_level=False)
    src = AxiStreamSource(AxiStreamBus.from_prefix(dut, "s_axis"), dut.clk_i, dut.rst_ni,
                          reset_active_level=False, byte_lanes=1)
    sink = AxiStreamSink(AxiStreamBus.from_prefix(dut, "m_axis"), dut.clk_i, dut.rst_ni,
                         reset_active_level=False, byte_lanes=1)
    # random pauses: about one cycle in four on the input, one in three on the output
    src.set_pause_generator(iter(lambda: rng.random() < 0.25, None))
    sink.set_pause_generator(iter(lambda: rng.random() < 0.33, None))
    await ClockCycles(dut.clk_i, 8)
    dut.rst_ni.value = 1
    await ClockCycles(dut.clk_i, 4)
    rule_errors = []
    for name, pre, sigs in (("m_axis", "m_axis_t", ("data", "user", "last")), ("s_axil R", "s_axil_r", ("data", "resp")),
                            ("s_axil B", "s_axil_b", ("resp",))):
        cocotb.start_soon(hold_rule(dut, dut.clk_i, name, getattr(dut, pre + "valid"), getattr(dut, pre + "ready"),
                                    [getattr(dut, pre + s) for s in sigs], rule_errors))

    async def rd(name):
        return int.from_bytes((await axil.read(REG[name], 4)).data, "little")

    async def wr(name, value):
        await axil.write(REG[name], int(value).to_bytes(4, "little"))

    assert await rd("ID") == 0x4353474D, "ID register"
    cfg0 = await rd("CFG_ID0")
    assert w <= (cfg0 & 0xFFFF) and h <= (cfg0 >> 16), f"frame {w}x{h} above the core's {cfg0 & 0xFFFF}x{cfg0 >> 16}"
    options = (int(rt["p2_adaptive"]) | int(rt["lr_check"]) << 1 | int(rt["subpixel"]) << 2 |
               int(rt["median"]) << 3 | int(rt["fill"]) << 4)
    for name, value in (("WIDTH", w), ("HEIGHT", h), ("NUM_DISP", rt["num_disp"]), ("P1", rt["p1"]),
                        ("P2", rt["p2"]), ("UNIQUENESS", rt["uniqueness"]), ("LR_TOL", rt["lr_tol"]),
                        ("OPTIONS", options), ("IRQ_ENABLE", 3)):
        await wr(name, value)
        assert await rd(name) == value, f"{name} reads back other than {value}"
    await wr("CTRL", 1)  # start

    for y in range(h):
        await src.send(AxiStreamFrame(tdata=[right[y][x] << 8 | left[y][x] for x in range(w)],
                                      tuser=[1 if (x == 0 and y == 0) else 0 for x in range(w)]))
    got = []
    for y in range(h):
        line = await with_timeout(sink.recv(), 2, "ms")
        assert len(line.tdata) == w, f"line {y}: {len(line.tdata)} beats, expected {w} (seed {seed})"
        tu = line.tuser if isinstance(line.tuser, list) else [line.tuser] * w
        assert (tu[0] & 1) == (1 if y == 0 else 0), f"line {y}: tuser[0] {tu[0] & 1} on its first beat"
        got.append((list(line.tdata), tu))
    if not dut.irq_o.value:
        await with_timeout(RisingEdge(dut.irq_o), 100, "us")
    assert await rd("IRQ_STATUS") & 3 == 1, "IRQ_STATUS: done only"
    assert await rd("FRAMES_DONE") == 1 and await rd("FRAMES_SEEN") == 1, "frame counters"
    status = await rd("STATUS")
    assert (status >> 8) & 0x1F == 0, f"STATUS errors 0x{(status >> 8) & 0x1F:x}"
    cycles = await rd("LAST_CYCLES")

    assert not rule_errors, f"{len(rule_errors)} AXI handshake rule violations, first: {rule_errors[0]}"
    bad = []
    for y in range(h):
        for x in range(w):
            d, tu = got[y][0][x], got[y][1][x]
            for stage, v in (("disparity", d), ("unfilled", (tu >> 1) & 0xFFFF), ("confidence", (tu >> 17) & 0xFF)):
                if v != want[stage][y][x]:
                    bad.append(f"stage {stage} x {x} y {y}: rtl {v} model {want[stage][y][x]} (seed {seed})")
    for b in bad[:20]:
        dut._log.error(b)
    assert not bad, f"{len(bad)} mismatches against the model, first: {bad[0] if bad else ''}"
    dut._log.info("csgm_axi_top %dx%d num_disp %d: %d pixels x 3 outputs equal to the model; %d cycles; pause seed %d",
                  w, h, rt["num_disp"], w * h, cycles, seed)
