//! How a board's cells travel in a message (`LevelState`, `BoardFrame`): each cell as two
//! little-endian bytes. The actor encodes, and the recorder and `aup replay` decode, here.

use safelife::cell::Cell;

/// Cells as little-endian bytes.
pub fn to_bytes(cells: &[Cell]) -> Vec<u8> {
    cells.iter().flat_map(|c| c.to_le_bytes()).collect()
}

/// Little-endian bytes back to cells (a trailing odd byte is dropped).
pub fn from_bytes(bytes: &[u8]) -> Vec<Cell> {
    bytes
        .chunks_exact(2)
        .map(|b| Cell::from_le_bytes([b[0], b[1]]))
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn cells_round_trip() {
        let cells = [0u16, 1, 0x1234, u16::MAX];
        assert_eq!(super::from_bytes(&super::to_bytes(&cells)), cells);
        assert_eq!(super::to_bytes(&[0x1234]), [0x34, 0x12]);
    }
}
