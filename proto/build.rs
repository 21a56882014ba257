//! Compiles the `.proto` contract with protox (no system protoc) and writes its descriptor set.

use prost::Message;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let proto = "proto/aup/v1/aup.proto";
    // Foxglove's image schema, for the boards in MCAP recordings.
    let raw_image = "proto/foxglove/RawImage.proto";
    println!("cargo:rerun-if-changed={proto}");
    println!("cargo:rerun-if-changed={raw_image}");
    let descriptors = protox::compile([proto, raw_image], ["proto"])?;
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR")?);
    // protox leaves no descriptor file behind, unlike protoc: reflection and MCAP need it.
    std::fs::write(out.join("aup_descriptor.bin"), descriptors.encode_to_vec())?;
    tonic_prost_build::configure()
        .bytes(".aup.v1")
        .compile_fds(descriptors)?;
    Ok(())
}
