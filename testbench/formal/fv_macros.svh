// Macros shared by the formal properties (docs/formal.md).  A cover is reachable when a BMC of
// its negation fails: run_formal.py defines FV_COVER_AS_ASSERT for those runs (ABC's bmc3 has no
// cover mode), yosys-smtbmc -c checks the plain covers.
`ifndef FV_MACROS_SVH
`define FV_MACROS_SVH
`ifdef FV_COVER_AS_ASSERT
`define FV_COVER(name, cond) name: assert (!(cond));
`else
`define FV_COVER(name, cond) name: cover (cond);
`endif
`endif
