"""The GUM ontology: shipped links, key spelling, and loading a user's OWL file."""

from semplan.semspec import default_ontology, load_owl, normalize

OWL = """<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
         xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#"
         xmlns:owl="http://www.w3.org/2002/07/owl#"
         xml:base="http://example.org/kitchen">
  <owl:Class rdf:about="http://example.org/kitchen#PouringAction">
    <rdfs:subClassOf rdf:resource="http://example.org/kitchen#Dispositive-Material-Action"/>
  </owl:Class>
  <owl:Class rdf:about="http://example.org/kitchen#Dispositive-Material-Action"/>
  <owl:ObjectProperty rdf:about="http://example.org/kitchen#pouringVessel">
    <rdfs:subPropertyOf rdf:resource="http://example.org/kitchen#instrumental"/>
  </owl:ObjectProperty>
</rdf:RDF>
"""


def test_shipped_links():
    onto = default_ontology()
    assert onto.is_sub("AffectingSpatialAction", "DispositiveMaterialAction")
    assert onto.is_sub("DispositiveMaterialAction", "AffectingAction")
    assert onto.is_sub("AffectingAction", "DoingAndHappening")
    assert onto.is_sub("DoingAndHappening", "Configuration")
    assert onto.is_sub("client", "beneficiary")
    assert onto.is_sub("manner", "generalizedMeans")
    assert onto.is_sub("placement", "thing")
    assert not onto.is_sub("beneficiary", "client")
    assert onto.knows("actee") and onto.knows("fn") and not onto.knows("a")


def test_names_are_case_and_hyphen_insensitive():
    assert normalize("Dispositive-Material-Action") == normalize("dispositivematerialaction")


def test_loading_an_owl_file(tmp_path):
    path = tmp_path / "kitchen.owl"
    path.write_text(OWL)
    onto = load_owl(path, default_ontology())
    assert onto.is_sub("PouringAction", "DispositiveMaterialAction")
    assert onto.is_sub("PouringAction", "DoingAndHappening")  # through the shipped links
    assert onto.is_sub("pouringVessel", "generalizedmeans")
    assert onto.kinds["pouringvessel"] == "relation"
