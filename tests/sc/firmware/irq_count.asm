/* Board test: counts the timer's interrupts (IRQ2, edge-sensitive) while MAIN computes all the
 * time. The ISR writes the count to external word COUNT_WORD, so every write shows the cycle at
 * which the interrupt was taken. MAIN is a loop of single-cycle instructions: an interrupt is
 * accepted at the first instruction boundary after the pin's synchroniser. The loop
 * runs 65535 x 3 cycles (4.9 ms), longer than the tests. */
#define COUNT_WORD 0x400100
#define IRQ2_VECTOR R8 = R8 + 1; DM(COUNT_WORD) = R8; RTI; NOP;
#define IRQ1_VECTOR RTI; NOP; NOP; NOP;
#include "vectors.inc"

.SEGMENT/PM seg_pmco;
start:
        R8 = 0; R1 = 0; R2 = 1;
        BIT SET MODE2 0x4;                  /* IRQ2E: edge */
        BIT SET IMASK 0x40;                 /* IRQ2I */
        BIT SET MODE1 0x1000;               /* IRPTEN */
        LCNTR = 0xFFFF, DO spin UNTIL LCE;
            R1 = R1 + R2;
            R3 = R1 + R2;
spin:       R4 = R3 + R1;
        IDLE;
.ENDSEG;
