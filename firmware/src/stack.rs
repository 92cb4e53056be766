//! The stack's high-water mark: the free RAM between the static data and the stack is painted
//! at start, and the deepest word no longer painted tells how far the stack grew.

const PAINT: u32 = 0xCAFE_F00D;
/// Left unpainted below the stack pointer at the time of painting: the painting function's
/// own frame.
const MARGIN: usize = 256;

extern "C" {
    static mut __sheap: u32;
    static _stack_start: u32;
}

fn bounds() -> (usize, usize) {
    // only the symbols' addresses are taken; the linker script defines both
    (
        core::ptr::addr_of!(__sheap) as usize,
        core::ptr::addr_of!(_stack_start) as usize,
    )
}

pub fn paint() {
    let (bottom, _) = bounds();
    let top = cortex_m::register::msp::read() as usize - MARGIN;
    let mut address = bottom;
    while address < top {
        // SAFETY: [bottom, top) lies between the end of the static data and the stack's
        // current depth: memory nothing else uses yet.
        unsafe { core::ptr::write_volatile(address as *mut u32, PAINT) };
        address += 4;
    }
}

/// The most bytes the stack has held since `paint`.
pub fn deepest() -> usize {
    let (bottom, top) = bounds();
    let mut address = bottom;
    // SAFETY: reads of the painted region, word-aligned (cortex-m-rt aligns `__sheap`).
    while address < top && unsafe { core::ptr::read_volatile(address as *const u32) } == PAINT {
        address += 4;
    }
    top - address
}
