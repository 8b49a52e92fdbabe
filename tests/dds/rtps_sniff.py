#!/usr/bin/env python3
"""Diagnostic tool (not a ctest; root): logs the RTPS packets on the loopback interface
whose UDP port belongs to domains FIRST..FIRST+COUNT-1, one line per packet: time, source
and destination port, bytes 4-7 of the sender's GUID prefix, and its submessages (DATA
with the writer's built-in entity and, for the authentication handshake, +Req / +Reply /
+Final; DST: the destination's prefix bytes 4-7; SEC_*: protected submessages). Used to
see the handshakes of a failed startup (docs/checks.md, "One UAV never discovered").
Usage: rtps_sniff.py OUTFILE FIRST COUNT (stop it with SIGTERM)"""
import socket
import struct
import sys
import time

FIRST, COUNT = int(sys.argv[2]), int(sys.argv[3])
LO, HI = 7400 + 250 * FIRST, 7400 + 250 * (FIRST + COUNT)
out = open(sys.argv[1], "w", buffering=1)
s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
s.bind(("lo", 0))
s.setsockopt(socket.SOL_SOCKET, 33, 64 << 20)  # SO_RCVBUFFORCE: fewer drops
ENT = {0x000100c2: "SPDPw", 0x000100c7: "SPDPr", 0x000201c3: "STATELESSw", 0x000201c4: "STATELESSr",
       0xff0202c3: "VOLw", 0xff0202c4: "VOLr", 0x000003c2: "EDPpubw", 0x000004c2: "EDPsubw",
       0xff0003c2: "sEDPpubw", 0xff0004c2: "sEDPsubw", 0xff0200c2: "sP2Pw", 0x000200c2: "P2Pw"}
while True:
    pkt, addr = s.recvfrom(70000)
    if addr[2] == socket.PACKET_OUTGOING:
        continue  # lo: every packet is seen twice
    if len(pkt) < 14 + 20 + 8:
        continue
    ip = pkt[14:]
    if ip[0] >> 4 != 4 or ip[9] != 17:
        continue
    ihl = (ip[0] & 15) * 4
    sport, dport = struct.unpack("!HH", ip[ihl:ihl + 4])
    if not (LO <= sport < HI or LO <= dport < HI):
        continue
    p = ip[ihl + 8:]
    if p[:4] != b"RTPS":
        continue
    prefix = p[8:20].hex()
    i, subs = 20, []
    while i + 4 <= len(p):
        sid, fl = p[i], p[i + 1]
        ln = struct.unpack("<H" if fl & 1 else ">H", p[i + 2:i + 4])[0]
        body = p[i + 4:i + 4 + ln] if ln else p[i + 4:]
        if sid == 0x15 and len(body) >= 20:  # DATA
            wid = struct.unpack(">I", body[8:12])[0]
            tag = ENT.get(wid, f"{wid:08x}")
            for t in (b"+Req", b"+Reply", b"+Final"):
                if t in body:
                    tag += t.decode()
            subs.append("DATA:" + tag)
        elif sid == 0x16:
            subs.append("DATAFRAG")
        elif sid == 0x0e and len(body) >= 12:
            subs.append("DST:" + body[:12].hex()[8:16])
        elif sid in (0x30, 0x31, 0x32, 0x33, 0x34):
            subs.append({0x30: "SEC_BODY", 0x31: "SEC_PREFIX", 0x32: "SEC_POSTFIX", 0x33: "SRTPS_PREFIX", 0x34: "SRTPS_POSTFIX"}[sid])
        elif sid == 0x07:
            subs.append("HB")
        elif sid == 0x06:
            subs.append("ACKNACK")
        elif sid not in (0x09, 0x0e):
            subs.append(f"s{sid:02x}")
        if ln == 0:
            break
        i += 4 + ln
    out.write(f"{time.time():.4f} {sport} {dport} {prefix[8:16]} {' '.join(subs)}\n")
