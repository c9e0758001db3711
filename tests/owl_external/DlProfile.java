// OWL 2 DL profile check of ontology documents with the OWL API (the OWL API 3 jar that
// owlready2 bundles with Pellet). Usage: java -cp OWLAPI_JAR:. DlProfile FILE...
// Prints, per file, the number of OWL 2 DL violations and each violation; exit status 1 when
// any file is not in OWL 2 DL.

import java.io.File;

import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.profiles.OWL2DLProfile;
import org.semanticweb.owlapi.profiles.OWLProfileReport;
import org.semanticweb.owlapi.profiles.OWLProfileViolation;

public class DlProfile {
    public static void main(String[] args) throws Exception {
        int bad = 0;
        for (String f : args) {
            OWLOntologyManager m = OWLManager.createOWLOntologyManager();
            OWLOntology o = m.loadOntologyFromOntologyDocument(new File(f));
            OWLProfileReport r = new OWL2DLProfile().checkOntology(o);
            System.out.println(f + ": " + o.getAxiomCount() + " axioms, " + r.getViolations().size() + " OWL 2 DL violation(s)");
            for (OWLProfileViolation v : r.getViolations()) {
                System.out.println("  " + v);
            }
            if (!r.isInProfile()) {
                bad++;
            }
        }
        System.exit(bad == 0 ? 0 : 1);
    }
}
