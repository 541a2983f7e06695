/* Interrupt vector table of the board test programs (sharc.md §7.1: 4 words per vector from
 * 0x20000). The including program defines IRQ2_VECTOR and IRQ1_VECTOR as four instructions. */
.SEGMENT/PM seg_rth;
        NOP; NOP; NOP; NOP;                 /* 0x00 EMUI */
        NOP; JUMP start; NOP; NOP;          /* 0x04 RSTI */
        NOP; NOP; NOP; NOP;                 /* 0x08 reserved */
        RTI; NOP; NOP; NOP;                 /* 0x0C SOVFI */
        RTI; NOP; NOP; NOP;                 /* 0x10 TMZHI */
        RTI; NOP; NOP; NOP;                 /* 0x14 VIRPTI */
        IRQ2_VECTOR                         /* 0x18 IRQ2I: the board timer */
        IRQ1_VECTOR                         /* 0x1C IRQ1I: DPRAM INT_R */
        RTI; NOP; NOP; NOP;                 /* 0x20 IRQ0I */
.ENDSEG;
