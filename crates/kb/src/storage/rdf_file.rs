//! RDF files: the format by extension, a file parsed into the triples of the default graph,
//! and the default graph written out, for every backend alike.

use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Cursor, Write};
use std::path::Path;

use oxigraph::io::{RdfFormat, RdfParser};
use oxigraph::model::Triple;

use crate::error::{Error, Result};
use crate::names::Names;

/// Largest RDF file `Kb::load` accepts (bytes).
pub const MAX_RDF_BYTES: u64 = 4 << 30;

/// The format of `path` by its extension: `.ttl` Turtle, `.nt` N-Triples, `.rdf` / `.owl` /
/// `.xml` RDF/XML, `.nq`, `.trig`, `.n3`.
pub(crate) fn format_of(path: &Path) -> Result<RdfFormat> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    Ok(match ext.as_str() {
        "ttl" | "turtle" => RdfFormat::Turtle,
        "nt" => RdfFormat::NTriples,
        "rdf" | "owl" | "xml" => RdfFormat::RdfXml,
        "nq" => RdfFormat::NQuads,
        "trig" => RdfFormat::TriG,
        "n3" => RdfFormat::N3,
        _ => {
            return Err(Error::Unsupported {
                message: format!(
                    "{}: unknown RDF format (extension .ttl, .nt, .rdf, .owl, .xml, .nq, .trig or .n3 expected)",
                    path.display()
                ),
            })
        }
    })
}

/// `path` opened for parsing (at most [`MAX_RDF_BYTES`]) and a parser of it into the default
/// graph, its base IRI the file's, blank nodes renamed apart from the store's. Every format but
/// RDF/XML is streamed from the file (a leading byte-order mark skipped), so that a load holds
/// the file's triples and not also its text; RDF/XML is read whole, its DOCTYPE entities
/// expanded first (see [`crate::rdfxml`]).
pub(crate) fn open(path: &Path) -> Result<(Box<dyn BufRead>, RdfParser)> {
    let format = format_of(path)?;
    let reader: Box<dyn BufRead> = if format == RdfFormat::RdfXml {
        let text = howmodels_io::read_text(path, MAX_RDF_BYTES)?;
        let text = crate::rdfxml::expand_doctype(&text, &path.display().to_string())?;
        Box::new(Cursor::new(text.into_bytes()))
    } else {
        howmodels_io::check_size(path, MAX_RDF_BYTES)?;
        let mut r = BufReader::with_capacity(1 << 16, File::open(path).map_err(|e| Error::io(path, e))?);
        if r.fill_buf().map_err(|e| Error::io(path, e))?.starts_with("\u{feff}".as_bytes()) {
            r.consume("\u{feff}".len());
        }
        Box::new(r)
    };
    let base = format!("file://{}", std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()).display());
    let parser = RdfParser::from_format(format)
        .with_base_iri(base.clone())
        .map_err(|e| Error::store(format!("{}: base IRI {base}", path.display()), e))?
        .with_default_graph(oxigraph::model::GraphName::DefaultGraph)
        .without_named_graphs()
        .rename_blank_nodes();
    Ok((reader, parser))
}

/// Writes `triples` to `path` (format by extension), the prefixes of `names` declared; their
/// number.
pub(crate) fn write(path: &Path, names: Names, triples: impl Iterator<Item = Result<Triple>>) -> Result<usize> {
    let format = format_of(path)?;
    let ser = names.serializer(format)?;
    let f = File::create(path).map_err(|e| Error::io(path, e))?;
    let mut w = ser.for_writer(BufWriter::new(f));
    let mut n = 0;
    for t in triples {
        w.serialize_triple(t?.as_ref()).map_err(|e| Error::io(path, e))?;
        n += 1;
    }
    let mut inner = w.finish().map_err(|e| Error::io(path, e))?;
    inner.flush().map_err(|e| Error::io(path, e))?;
    Ok(n)
}
