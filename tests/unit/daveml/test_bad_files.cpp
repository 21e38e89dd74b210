// Bad DAVE-ML texts: each fails with a ConfigError naming the file, the line of the offending
// element and the variable (or table, function, shot), with the rule broken. Lines: the body of
// text::davefunc starts on line 2.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <string>

#include "config_error.hpp"
#include "daveml_text.hpp"
#include "uavdyn/daveml/check_data.hpp"

namespace uavdyn::daveml {
namespace {

using ::testing::HasSubstr;
using text::calc;
using text::davefunc;
using text::input;

std::string compile_error(const std::string& body) {
  return uavdyn::test::config_error_of([&] { text::compile_text(body); });
}

std::string parse_error(const std::string& xml) {
  return uavdyn::test::config_error_of([&] { parse_document(xml, "bad.dml"); });
}

TEST(DavemlBadFiles, NotXml) {
  const std::string e = parse_error("<DAVEfunc>\n<variableDef varID=\"a\">\n</DAVEfunc>\n");
  EXPECT_THAT(e, HasSubstr("bad.dml:3: not well-formed XML"));
  EXPECT_THAT(parse_error("this is not XML at all"), HasSubstr("bad.dml:1: not well-formed XML"));
}

TEST(DavemlBadFiles, GarbageAndEmpty) {
  EXPECT_THAT(parse_error(std::string("\x01\xff\xfe garbage \x00\x13", 14)), HasSubstr("bad.dml:1: not well-formed XML"));
  EXPECT_THAT(parse_error(""), HasSubstr("bad.dml:1: the file is empty"));
  EXPECT_THAT(parse_error("  \n\n "), HasSubstr("the file is empty"));
}

TEST(DavemlBadFiles, RootIsNotDavefunc) {
  EXPECT_THAT(parse_error("<?xml version=\"1.0\"?>\n<html><body/></html>"),
              HasSubstr("bad.dml:2: the root element is <html>: a DAVE-ML file's root must be <DAVEfunc>"));
}

TEST(DavemlBadFiles, VariableUsedWithoutAnyDefinition) {
  const std::string e =
      compile_error(input("alpha") + calc("f", "<apply><plus/><ci>alpha</ci>\n<ci>alpah2</ci></apply>"));
  EXPECT_THAT(e, HasSubstr("test.dml:4: variableDef 'f': <ci>: 'alpah2' names no variableDef"));
  EXPECT_THAT(e, HasSubstr("did you mean 'alpha'"));
}

TEST(DavemlBadFiles, FunctionInputWithoutDefinition) {
  const std::string body = "<variableDef varID=\"f\" units=\"nd\"/>\n"
                           "<breakpointDef bpID=\"B\"><bpVals>0 1</bpVals></breakpointDef>\n"
                           "<function name=\"F\">\n<independentVarRef varID=\"mach\"/>\n<dependentVarRef varID=\"f\"/>"
                           "<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"B\"/></breakpointRefs>"
                           "<dataTable>1 2</dataTable></griddedTableDef></functionDefn></function>\n";
  EXPECT_THAT(compile_error(body),
              HasSubstr("test.dml:5: function 'F': independentVarRef: 'mach' names no variableDef"));
}

TEST(DavemlBadFiles, ACycle) {
  const std::string e = compile_error(input("x") + calc("a", "<apply><plus/><ci>b</ci><ci>x</ci></apply>") +
                                      calc("b", "<apply><times/><ci>c</ci><cn>2</cn></apply>") +
                                      calc("c", "<apply><minus/><ci>a</ci></apply>"));
  EXPECT_THAT(e, HasSubstr("test.dml:3: variableDef 'a': a cycle of definitions (a -> b -> c -> a)"));
  EXPECT_THAT(compile_error(calc("s", "<apply><plus/><ci>s</ci><cn>1</cn></apply>")),
              HasSubstr("test.dml:2: variableDef 's': a cycle of definitions (s -> s)"));
}

TEST(DavemlBadFiles, TableSizeDoesNotMatchItsBreakpoints) {
  const std::string body = input("x") + input("y") + "<variableDef varID=\"f\" units=\"nd\"/>\n" +
                           "<breakpointDef bpID=\"BX\"><bpVals>0 1 2</bpVals></breakpointDef>\n"
                           "<breakpointDef bpID=\"BY\"><bpVals>0 1</bpVals></breakpointDef>\n"
                           "<griddedTableDef gtID=\"T\">\n<breakpointRefs><bpRef bpID=\"BX\"/><bpRef bpID=\"BY\"/>"
                           "</breakpointRefs><dataTable>1 2 3 4 5</dataTable></griddedTableDef>\n"
                           "<function name=\"F\"><independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"
                           "<dependentVarRef varID=\"f\"/><functionDefn><griddedTableRef gtID=\"T\"/></functionDefn>"
                           "</function>\n";
  EXPECT_THAT(compile_error(body), HasSubstr("test.dml:7: griddedTableDef 'T' (function 'F', variable 'f'): 5 values, "
                                             "but its breakpoints (BX 3 x BY 2) need 6"));
}

TEST(DavemlBadFiles, TableAndFunctionDimensionsDiffer) {
  const std::string body = input("x") + "<variableDef varID=\"f\" units=\"nd\"/>\n" +
                           "<breakpointDef bpID=\"BX\"><bpVals>0 1</bpVals></breakpointDef>\n"
                           "<function name=\"F\"><independentVarRef varID=\"x\"/><independentVarRef varID=\"x\"/>"
                           "<dependentVarRef varID=\"f\"/><functionDefn><griddedTableDef gtID=\"T\"><breakpointRefs>"
                           "<bpRef bpID=\"BX\"/></breakpointRefs><dataTable>1 2</dataTable></griddedTableDef>"
                           "</functionDefn></function>\n";
  EXPECT_THAT(compile_error(body), HasSubstr("1 breakpoint sets but 2 independentVarRefs"));
}

TEST(DavemlBadFiles, BreakpointsNotIncreasingAndUnknownReferences) {
  EXPECT_THAT(compile_error("<breakpointDef bpID=\"B\"><bpVals>0 2 1</bpVals></breakpointDef>\n"),
              HasSubstr("test.dml:2: breakpointDef 'B': breakpoint 3 = 1 after 2: must be strictly increasing"));
  const std::string body = input("x") + "<variableDef varID=\"f\" units=\"nd\"/>\n" +
                           "<function name=\"F\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"f\"/>"
                           "<functionDefn><griddedTableRef gtID=\"NOPE\"/></functionDefn></function>\n";
  EXPECT_THAT(compile_error(body), HasSubstr("test.dml:4: function 'F': griddedTableRef 'NOPE' names no griddedTableDef"));
}

TEST(DavemlBadFiles, UnknownMathmlElement) {
  const std::string e = compile_error(input("x") + calc("f", "<apply><sinh/><ci>x</ci></apply>"));
  EXPECT_THAT(e, HasSubstr("test.dml:3: variableDef 'f': unknown MathML element <sinh>"));
  EXPECT_THAT(e, HasSubstr("did you mean <sin>"));
  EXPECT_THAT(compile_error(input("x") + calc("g", "<apply><csymbol definitionURL=\"x#sign\">sign</csymbol>"
                                                   "<ci>x</ci></apply>")),
              HasSubstr("variableDef 'g': unknown csymbol 'sign'"));
  EXPECT_THAT(compile_error(calc("h", "<mtext>1</mtext>")), HasSubstr("variableDef 'h': unknown MathML element <mtext>"));
}

TEST(DavemlBadFiles, WrongOperandCountsAndNumbers) {
  EXPECT_THAT(compile_error(input("x") + calc("f", "<apply><divide/><ci>x</ci></apply>")),
              HasSubstr("test.dml:3: variableDef 'f': <divide> has 1 operands: it takes 2"));
  EXPECT_THAT(compile_error(calc("f", "<apply><plus/><cn>1.2.3</cn></apply>")),
              HasSubstr("variableDef 'f': <cn> = '1.2.3': must be a finite number"));
  EXPECT_THAT(compile_error(calc("f", "<cn>nan</cn>")), HasSubstr("must be a finite number"));
  EXPECT_THAT(compile_error("<variableDef varID=\"k\" units=\"nd\" initialValue=\"1e999\"/>\n"),
              HasSubstr("test.dml:2: variableDef 'k': initialValue = '1e999': must be a finite number"));
  EXPECT_THAT(compile_error("<variableDef units=\"nd\"/>\n"), HasSubstr("test.dml:2: <variableDef> has no varID"));
}

TEST(DavemlBadFiles, DuplicateDefinitions) {
  EXPECT_THAT(compile_error(input("x") + input("x")),
              HasSubstr("test.dml:3: variableDef 'x': the varID is defined twice (first at line 2)"));
}

TEST(DavemlBadFiles, UnsupportedTableKindsAreNamed) {
  EXPECT_THAT(compile_error("<ungriddedTableDef gtID=\"U\"/>\n"), HasSubstr("test.dml:2: <ungriddedTableDef> is not supported"));
  const std::string body = input("x") + "<variableDef varID=\"f\" units=\"nd\"/>\n" +
                           "<function name=\"F\"><independentVarRef varID=\"x\" interpolate=\"cubicSpline\"/>"
                           "<dependentVarRef varID=\"f\"/></function>\n";
  EXPECT_THAT(compile_error(body), HasSubstr("independentVarRef 'x': interpolate = 'cubicSpline'"));
}

TEST(DavemlBadFiles, MissingInputOfAStaticShot) {
  const std::string body = input("x") + input("y") + calc("f", "<apply><plus/><ci>x</ci><ci>y</ci></apply>") +
                           "<checkData>\n<staticShot name=\"s1\">\n<checkInputs><signal><signalName>x</signalName>"
                           "<signalValue>1</signalValue></signal></checkInputs><checkOutputs><signal><signalName>f"
                           "</signalName><signalValue>1</signalValue><tol>0</tol></signal></checkOutputs>"
                           "</staticShot></checkData>\n";
  const Document doc = parse_document(davefunc(body), "test.dml");
  const Program p = Program::compile(doc);
  EXPECT_THAT(uavdyn::test::config_error_of([&] { run_check_data(p, doc); }),
              HasSubstr("test.dml:6: staticShot 's1': a missing input: 'y' (y, line 3) has no initialValue"));
}

TEST(DavemlBadFiles, StaticShotSignalNamingNoVariable) {
  const std::string body = input("x") + calc("f", "<ci>x</ci>") +
                           "<checkData><staticShot name=\"s1\"><checkInputs>\n<signal><signalName>xx_typo</signalName>"
                           "<signalValue>1</signalValue></signal></checkInputs></staticShot></checkData>\n";
  const Document doc = parse_document(davefunc(body), "test.dml");
  const Program p = Program::compile(doc);
  EXPECT_THAT(uavdyn::test::config_error_of([&] { run_check_data(p, doc); }),
              HasSubstr("test.dml:5: staticShot 's1': signal names no variable"));
}

TEST(DavemlBadFiles, AHostileEntityIsNotExpanded) {
  // An external entity must not be read (no XXE): libxml2 is run without entity substitution.
  const std::string xml = "<?xml version=\"1.0\"?>\n<!DOCTYPE DAVEfunc [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>\n"
                          "<DAVEfunc><variableDef varID=\"k\" units=\"nd\" initialValue=\"1\"><description>&x;"
                          "</description></variableDef></DAVEfunc>\n";
  const Document doc = parse_document(xml, "x.dml");
  ASSERT_EQ(doc.variables.size(), 1U);
}

TEST(DavemlBadFiles, DeepNestingIsRefusedByTheXmlReader) {
  // 10000 nested applies: libxml2's depth limit (256) refuses it before any recursion of ours.
  std::string math;
  for (int i = 0; i < 10000; ++i) {
    math += "<apply><minus/>";
  }
  math += "<cn>1</cn>";
  for (int i = 0; i < 10000; ++i) {
    math += "</apply>";
  }
  EXPECT_THAT(compile_error(calc("f", math)), HasSubstr("test.dml:2: not well-formed XML"));
}

TEST(DavemlBadFiles, ALongChainOfDefinitionsCompiles) {
  // v0 = 1, v_k = v_(k-1) + 1, listed last to first: the order is found without deep recursion.
  constexpr int kN = 5000;
  std::string body;
  // (append, not "v" + std::to_string(k): GCC 12 at -O3 warns a false -Wrestrict on the latter.)
  const auto name = [](int k) { return std::string("v").append(std::to_string(k)); };
  for (int k = kN - 1; k > 0; --k) {
    const std::string sum =
        std::string("<apply><plus/><ci>").append(name(k - 1)).append("</ci><cn>1</cn></apply>");
    body += calc(name(k), sum);
  }
  body += "<variableDef varID=\"v0\" units=\"nd\" initialValue=\"1\"/>\n";
  const Program p = text::compile_text(body);
  ProgramData d = p.make_data();
  p.evaluate(d);
  EXPECT_EQ(d.values[static_cast<std::size_t>(p.index(name(kN - 1)))], kN);
}

}  // namespace
}  // namespace uavdyn::daveml
