/* Board test: MAIN sleeps in IDLE and leaves it on each timer tick (IRQ2, edge). After each
 * wake-up it writes the number of ticks to external word TICK_WORD and toggles FLAG0 (an
 * output). The ISR only returns. */
#define TICK_WORD 0x400100
#define IRQ2_VECTOR RTI; NOP; NOP; NOP;
#define IRQ1_VECTOR RTI; NOP; NOP; NOP;
#include "vectors.inc"

.SEGMENT/PM seg_pmco;
start:
        R0 = 0;
        BIT SET MODE2 0x8004;               /* FLG0O: FLAG0 is an output; IRQ2E: edge */
        BIT SET IMASK 0x40;                 /* IRQ2I */
        BIT SET MODE1 0x1000;               /* IRPTEN */
sleep:
        IDLE;
        R0 = R0 + 1;
        DM(TICK_WORD) = R0;
        BIT TGL ASTAT 0x80000;              /* FLG0 */
        JUMP sleep;
.ENDSEG;
