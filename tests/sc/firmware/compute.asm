/* Benchmark firmware (b): MAIN computes all the time (a loop of single-cycle ALU instructions);
 * the timer ISR (IRQ2) counts ticks into external word TICK_WORD. */
#define TICK_WORD 0x400100
#define IRQ2_VECTOR R8 = R8 + 1; DM(TICK_WORD) = R8; RTI; NOP;
#define IRQ1_VECTOR RTI; NOP; NOP; NOP;
#include "vectors.inc"

.SEGMENT/PM seg_pmco;
start:
        R8 = 0; R1 = 0; R2 = 1;
        BIT SET MODE2 0x4;
        BIT SET IMASK 0x40;
        BIT SET MODE1 0x1000;
again:
        LCNTR = 0xFFFF, DO spin UNTIL LCE;
            R1 = R1 + R2;
            R3 = R1 + R2;
            R4 = R3 * R2 (SSI);
spin:       R5 = R4 - R1;
        JUMP again;
.ENDSEG;
