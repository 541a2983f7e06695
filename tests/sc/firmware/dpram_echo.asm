/* Board test: a DPRAM echo. The host writes a value to word IN_WORD and a number n to the DSP's
 * mailbox (0xFFF, INT_R on IRQ1, level-sensitive); the ISR reads the mailbox (which clears
 * INT_R), writes value + n to OUT_WORD and the number of commands served to COUNT_WORD, then n
 * to the host's mailbox (0xFFE, INT_L). MAIN sleeps in IDLE. */
#include "dpram_protocol.h"
#define DP(w) (DP_DSP_BASE + (w))
#define IN_WORD 0x100
#define OUT_WORD 0x101
#define COUNT_WORD 0x102
#define IRQ2_VECTOR RTI; NOP; NOP; NOP;
#define IRQ1_VECTOR JUMP echo; NOP; NOP; NOP;
#include "vectors.inc"

.SEGMENT/PM seg_pmco;
start:
        R10 = 0;
        BIT SET IMASK 0x80;                 /* IRQ1I; MODE2.IRQ1E = 0 (reset): level */
        BIT SET MODE1 0x1000;               /* IRPTEN */
sleep:
        IDLE;
        JUMP sleep;

echo:
        R8 = DM(DP(DP_MBOX_TO_DSP));        /* n; clears INT_R */
        R9 = DM(DP(IN_WORD));
        R9 = R9 + R8;
        DM(DP(OUT_WORD)) = R9;
        R10 = R10 + 1;
        DM(DP(COUNT_WORD)) = R10;
        DM(DP(DP_MBOX_TO_HOST)) = R8;       /* INT_L */
        RTI;
.ENDSEG;
