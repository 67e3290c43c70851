// OpenSim scalar functions (sinew/models/function.hpp) and their .osim reader
// (models/src/osim_function.hpp): values against hand / reference numbers,
// exact derivatives against central differences, XML layouts, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "../../models/src/osim_function.hpp"
#include "../common/finite_difference.hpp"
#include "sinew/models/errors.hpp"
#include "sinew/models/function.hpp"

namespace sm = sinew::models;
using sinew::testing::checkDerivative;

namespace {

const std::vector<double> kKneeX = {-2.0944, -1.74533, -1.39626, -1.0472,  -0.698132, -0.349066,
                                    -0.174533, 0.197344, 0.337395, 0.490178, 1.52146,  2.0944};
const std::vector<double> kKneeY = {-0.0032,  0.00179,  0.00411,   0.0041,    0.00212,   -0.001,
                                    -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525};

// f' and f'' against central differences of f and f' at every x in `xs`,
// skipping points within 2h of any of `kinks` (where a derivative jumps).
void expectDerivativesMatch(const sm::Function& f, const std::vector<double>& xs, const std::vector<double>& kinks1,
                            const std::vector<double>& kinks2, bool second_is_zero = false) {
  const double h = 1e-6;
  auto near = [&](double x, const std::vector<double>& k) {
    for (double v : k) {
      if (std::abs(x - v) < 2 * h) return true;
    }
    return false;
  };
  for (double x : xs) {
    SCOPED_TRACE(f.typeName() + " at x = " + std::to_string(x));
    // Where f (f') does not change over [x-h, x+h], f' (f'') must be 0; elsewhere
    // checkDerivative (which refuses an unchanged value) compares them.
    if (f.value(x + h) == f.value(x - h)) {
      EXPECT_EQ(f.derivative(x, 1), 0.0);
    } else if (!near(x, kinks1)) {
      EXPECT_TRUE(checkDerivative([&](double t) { return f.value(t); }, x, f.derivative(x, 1), h, 1e-6, 1e-9));
    }
    if (second_is_zero || f.derivative(x + h, 1) == f.derivative(x - h, 1)) {
      EXPECT_EQ(f.derivative(x, 2), 0.0);
    } else if (!near(x, kinks2)) {
      EXPECT_TRUE(
          checkDerivative([&](double t) { return f.derivative(t, 1); }, x, f.derivative(x, 2), h, 1e-5, 1e-8));
    }
  }
}

// Many x: a grid from lo to hi, each knot and points just beside it.
std::vector<double> samplePoints(const std::vector<double>& knots, double lo, double hi) {
  std::vector<double> xs;
  for (int i = 0; i <= 97; ++i) xs.push_back(lo + (hi - lo) * i / 97.0);
  for (double k : knots) {
    for (double d : {-1e-3, -1e-5, 1e-5, 1e-3}) xs.push_back(k + d);
  }
  return xs;
}

sm::FunctionPtr parse(const std::string& xml, const char* holder = nullptr) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(xml.c_str()));
  sm::detail::XmlContext ctx("f.osim", xml);
  pugi::xml_node el = doc.document_element();
  if (holder) el = sm::detail::functionChild(el);
  EXPECT_TRUE(el);
  return sm::detail::readFunction(ctx, el);
}

void expectParseError(const std::string& xml, const std::vector<std::string>& parts) {
  try {
    parse(xml);
    ADD_FAILURE() << "no error for " << xml;
  } catch (const sm::ParseError& e) {
    for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Function, ConstantLinearPolynomial) {
  const auto c = sm::makeConstant(2.5);
  EXPECT_EQ(c->value(-7), 2.5);
  EXPECT_EQ(c->derivative(3, 1), 0.0);
  EXPECT_EQ(c->derivative(3, 2), 0.0);
  EXPECT_TRUE(c->isConstant());
  EXPECT_THROW(c->derivative(0, 3), std::invalid_argument);

  const auto l = sm::makeLinear(-0.5, 2.0);  // slope, intercept
  EXPECT_DOUBLE_EQ(l->value(4.0), 0.0);
  EXPECT_EQ(l->derivative(1.0, 1), -0.5);
  EXPECT_FALSE(l->isConstant());
  expectDerivativesMatch(*l, samplePoints({}, -5, 5), {}, {}, true);

  // Highest power first: 2x^3 - x + 4.
  const auto p = sm::makePolynomial({2.0, 0.0, -1.0, 4.0});
  EXPECT_DOUBLE_EQ(p->value(2.0), 18.0);
  EXPECT_DOUBLE_EQ(p->derivative(2.0, 1), 23.0);
  EXPECT_DOUBLE_EQ(p->derivative(2.0, 2), 24.0);
  expectDerivativesMatch(*p, samplePoints({}, -3, 3), {}, {});
  EXPECT_DOUBLE_EQ(sm::makePolynomial({7.0})->value(3.0), 7.0);
  EXPECT_EQ(sm::makePolynomial({7.0})->derivative(3.0, 1), 0.0);
  EXPECT_THROW(sm::makePolynomial({}), std::invalid_argument);
}

TEST(Function, PiecewiseLinearHandValuesAndExtrapolation) {
  const std::vector<double> x = {0, 1, 3}, y = {1, 3, 2};
  const auto f = sm::makePiecewiseLinear(x, y);
  EXPECT_DOUBLE_EQ(f->value(0.5), 2.0);
  EXPECT_DOUBLE_EQ(f->value(2.0), 2.5);
  EXPECT_DOUBLE_EQ(f->value(-1.0), -1.0);  // first segment's line continued
  EXPECT_DOUBLE_EQ(f->value(5.0), 1.0);    // last segment's line continued
  EXPECT_DOUBLE_EQ(f->derivative(-1.0, 1), 2.0);
  EXPECT_DOUBLE_EQ(f->derivative(5.0, 1), -0.5);
  EXPECT_DOUBLE_EQ(f->derivative(0.2, 1), 2.0);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(f->value(x[i]), y[i]);
  expectDerivativesMatch(*f, samplePoints(x, -2, 5), x, {}, true);
  const auto two = sm::makePiecewiseLinear({1, 2}, {0, 4});
  EXPECT_DOUBLE_EQ(two->value(2.0), 4.0);
  EXPECT_DOUBLE_EQ(two->value(1.5), 2.0);
  EXPECT_DOUBLE_EQ(two->derivative(2.0, 1), 4.0);
}

TEST(Function, SimmSplineReproducesCubicsAndExtrapolatesLinearly) {
  // OpenSim's end conditions match s''' to third divided differences, so a
  // cubic is reproduced exactly by >= 4 points (a natural spline would not).
  auto cubic = [](double t) { return 0.3 * t * t * t - t * t + 2 * t - 1; };
  auto d1 = [](double t) { return 0.9 * t * t - 2 * t + 2; };
  auto d2 = [](double t) { return 1.8 * t - 2; };
  const std::vector<double> x = {-1.0, -0.2, 0.5, 0.7, 1.9, 3.0};
  std::vector<double> y;
  for (double t : x) y.push_back(cubic(t));
  for (const auto& f : {sm::makeSimmSpline(x, y), sm::makeNaturalCubicSpline(x, y)}) {
    for (double t = -1.0; t <= 3.0; t += 0.0625) {
      EXPECT_NEAR(f->value(t), cubic(t), 1e-12) << t;
      EXPECT_NEAR(f->derivative(t, 1), d1(t), 1e-11) << t;
      EXPECT_NEAR(f->derivative(t, 2), d2(t), 1e-10) << t;
    }
    // Outside: the tangent line at the end knot, f'' = 0.
    EXPECT_NEAR(f->value(-2.0), cubic(-1.0) - d1(-1.0), 1e-12);
    EXPECT_NEAR(f->value(4.5), cubic(3.0) + 1.5 * d1(3.0), 1e-11);
    EXPECT_NEAR(f->derivative(4.5, 1), d1(3.0), 1e-11);
    EXPECT_EQ(f->derivative(4.5, 2), 0.0);
    EXPECT_EQ(f->derivative(-2.0, 2), 0.0);
    EXPECT_NEAR(f->derivative(3.0, 2), d2(3.0), 1e-10);  // at the end knot itself
    expectDerivativesMatch(*f, samplePoints(x, -2, 4), {}, {x.front(), x.back()});
  }
  EXPECT_EQ(sm::makeSimmSpline(x, y)->typeName(), "SimmSpline");
  EXPECT_EQ(sm::makeNaturalCubicSpline(x, y)->typeName(), "NaturalCubicSpline");
}

TEST(Function, SimmSplineThreeAndTwoPoints) {
  // 3 points: OpenSim's end rows have right-hand side 0 (s''' = 0), i.e. the
  // parabola through them: (0,1), (1,2), (3,0) -> 1 + 5/3 x - 2/3 x^2.
  const auto p = sm::makeSimmSpline({0, 1, 3}, {1, 2, 0});
  auto par = [](double t) { return 1 + 5.0 / 3 * t - 2.0 / 3 * t * t; };
  for (double t : {0.0, 0.5, 1.0, 2.0, 2.9, 3.0}) {
    EXPECT_NEAR(p->value(t), par(t), 1e-14) << t;
    EXPECT_NEAR(p->derivative(t, 1), 5.0 / 3 - 4.0 / 3 * t, 1e-14) << t;
    EXPECT_NEAR(p->derivative(t, 2), -4.0 / 3, 1e-14) << t;
  }
  EXPECT_NEAR(p->value(-1.0), 1 - 5.0 / 3, 1e-14);
  EXPECT_NEAR(p->value(4.0), 0 - 7.0 / 3, 1e-14);
  EXPECT_NEAR(p->derivative(4.0, 1), -7.0 / 3, 1e-14);
  EXPECT_EQ(p->derivative(4.0, 2), 0.0);
  const auto l = sm::makeSimmSpline({1, 3}, {2, 6});
  EXPECT_DOUBLE_EQ(l->value(2.0), 4.0);
  EXPECT_DOUBLE_EQ(l->value(0.0), 0.0);
  EXPECT_DOUBLE_EQ(l->value(4.0), 8.0);
  EXPECT_DOUBLE_EQ(l->derivative(2.0, 1), 2.0);
  EXPECT_EQ(l->derivative(2.0, 2), 0.0);
}

TEST(Function, Gait2392KneeSplineInMultiplier) {
  const auto s = sm::makeSimmSpline(kKneeX, kKneeY);
  for (size_t i = 0; i < kKneeX.size(); ++i) EXPECT_NEAR(s->value(kKneeX[i]), kKneeY[i], 1e-15);
  // {x, f, f', f''} of OpenSim's SimmSpline calcValue / calcDerivative for this
  // data (OpenSim's own algorithm, evaluated outside Sinew).
  const double ref[][4] = {
      {-2.5, -0.0106896692091955, 0.0184656538688253, 0},
      {-2.0944, -0.0032, 0.0184656538688253, -0.0248250975861804},
      {-1.9, -6.95772035130011e-05, 0.0137906855206737, -0.0232712845964494},
      {-1.2, 0.00438312310890531, -0.000430355106461703, -0.0185966939237939},
      {-0.5, 0.000549331113230039, -0.00899305252809889, -0.0142176345081116},
      {0, -0.00449985651753601, -0.00564688420955704, 0.023767834422455},
      {0.25, -0.00532275718781793, -0.00156401962759364, 0.00843926711179131},
      {0.4, -0.00549884867899355, -0.000944980641935571, 0.00242635696790692},
      {1, -0.00566527779645338, 0.000245939944039285, 0.00121397447905888},
      {2, -0.00525581232145143, 0.000132788895625152, -0.00142665347968919},
      {2.0944, -0.00525, -1.35261415611428e-05, -0.00167324137595266},
      {2.3, -0.00525278097470497, -1.35261415611428e-05, 0},
  };
  const double scale = 1.14724;
  const auto m = sm::makeMultiplier(s, scale);
  EXPECT_EQ(m->typeName(), "MultiplierFunction");
  for (const auto& r : ref) {
    EXPECT_NEAR(s->value(r[0]), r[1], 1e-15) << r[0];
    EXPECT_NEAR(s->derivative(r[0], 1), r[2], 1e-14) << r[0];
    EXPECT_NEAR(s->derivative(r[0], 2), r[3], 1e-13) << r[0];
    EXPECT_NEAR(m->value(r[0]), scale * r[1], 1e-15) << r[0];
    EXPECT_NEAR(m->derivative(r[0], 1), scale * r[2], 1e-14) << r[0];
    EXPECT_NEAR(m->derivative(r[0], 2), scale * r[3], 1e-13) << r[0];
  }
  const std::vector<double> ends = {kKneeX.front(), kKneeX.back()};
  expectDerivativesMatch(*s, samplePoints(kKneeX, -2.6, 2.6), {}, ends);
  expectDerivativesMatch(*m, samplePoints(kKneeX, -2.6, 2.6), {}, ends);
  EXPECT_FALSE(m->isConstant());
  EXPECT_TRUE(sm::makeMultiplier(sm::makeConstant(2), 3)->isConstant());
  EXPECT_EQ(sm::makeMultiplier(sm::makeConstant(2), 3)->value(1), 6.0);
}

TEST(Function, GcvSplineMatchesGcvspl) {
  // OpenSim's testControllers_TugOfWar.osim GCVSpline (error_variance 0).
  const std::vector<double> x = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1};
  const std::vector<double> y = {0.573621,  0.44629,    0.319214,  0.183898,  0.0920755, 0.0407125,
                                 -0.0085371, -0.040781, -0.0774591, -0.133466, -0.219896};
  // {degree, x, f, f', f''} from Woltring's GCVSPL (Simbody's copy, mode 3,
  // error variance 0, as SimTK::SplineFitter::fitFromErrorVariance calls it)
  // and its SPLDER, evaluated outside Sinew.
  const double ref[][5] = {
      {3, -0.2, 0.830852183219, -1.2861559161, 0},
      {3, 0.05, 0.509473778146, -1.27652147902, 0.385377482884},
      {3, 0.55, 0.0151439784081, -0.513361745235, 0.75497727352},
      {3, 0.93, -0.156915781979, -0.831660435015, -2.91672708377},
      {3, 1.2, -0.406645176589, -0.933745882947, 0},
      {5, -0.2, 0.868930735821, -1.61567564986, 1.39126970751},
      {5, 0.05, 0.508471964913, -1.2695619033, 1.25497528199},
      {5, 0.55, 0.0151444023673, -0.512132330343, 0.731530238719},
      {5, 0.93, -0.155749932715, -0.793239641353, -3.43549994799},
      {5, 1.2, -0.49954867091, -1.75557644577, -3.57313091217},
  };
  for (const auto& r : ref) {
    const auto f = sm::makeGcvSpline(int(r[0]), x, y);
    EXPECT_NEAR(f->value(r[1]), r[2], 1e-9) << r[0] << " " << r[1];
    EXPECT_NEAR(f->derivative(r[1], 1), r[3], 1e-8) << r[0] << " " << r[1];
    EXPECT_NEAR(f->derivative(r[1], 2), r[4], 1e-7) << r[0] << " " << r[1];
  }
  for (int degree : {1, 3, 5, 7}) {
    const auto f = sm::makeGcvSpline(degree, x, y);
    EXPECT_EQ(f->typeName(), "GCVSpline");
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(f->value(x[i]), y[i], 1e-10) << degree;
    if (degree == 1) {
      EXPECT_NEAR(f->value(-0.5), y.front(), 1e-12);  // natural linear: constant outside
      EXPECT_NEAR(f->value(0.05), 0.5 * (y[0] + y[1]), 1e-12);
      expectDerivativesMatch(*f, samplePoints(x, -0.4, 1.4), x, {}, true);
    } else {
      // Degree 3: f'' jumps to 0 at the ends only through roundoff (natural),
      // so every point is checked.
      expectDerivativesMatch(*f, samplePoints(x, -0.4, 1.4), {}, {});
    }
  }
  EXPECT_THROW(sm::makeGcvSpline(4, x, y), std::invalid_argument);
  EXPECT_THROW(sm::makeGcvSpline(5, {0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}), std::invalid_argument);  // needs 6
}

TEST(Function, FactoriesRejectBadKnots) {
  EXPECT_THROW(sm::makeSimmSpline({0, 1, 1, 2}, {0, 1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(sm::makeSimmSpline({0, 1, 2}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(sm::makeSimmSpline({0}, {0}), std::invalid_argument);
  EXPECT_THROW(sm::makePiecewiseLinear({0, 2, 1}, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(sm::makeMultiplier(nullptr, 2.0), std::invalid_argument);
}

TEST(OsimFunction, ReadsEveryType) {
  auto f = parse("<Constant><value>0.25</value></Constant>");
  EXPECT_EQ(f->typeName(), "Constant");
  EXPECT_EQ(f->value(9), 0.25);
  EXPECT_EQ(parse("<Constant/>")->value(1), 0.0);  // OpenSim default
  f = parse("<LinearFunction name=\"function\"><coefficients> 2 -1</coefficients></LinearFunction>");
  EXPECT_EQ(f->typeName(), "LinearFunction");
  EXPECT_DOUBLE_EQ(f->value(3), 5.0);
  EXPECT_DOUBLE_EQ(parse("<LinearFunction/>")->value(3), 3.0);  // default 1 0
  f = parse("<PolynomialFunction><coefficients>1 0 -2</coefficients></PolynomialFunction>");
  EXPECT_DOUBLE_EQ(f->value(3), 7.0);
  f = parse("<PiecewiseLinearFunction><x>0 1 2</x><y>0 2 3</y></PiecewiseLinearFunction>");
  EXPECT_EQ(f->typeName(), "PiecewiseLinearFunction");
  EXPECT_DOUBLE_EQ(f->value(1.5), 2.5);
  f = parse("<NaturalCubicSpline name=\"\"><x>0 1 2 3</x><y>0 1 8 27</y></NaturalCubicSpline>");
  EXPECT_EQ(f->typeName(), "NaturalCubicSpline");
  EXPECT_NEAR(f->value(1.5), 3.375, 1e-12);  // SimmSpline's rules: reproduces x^3
  f = parse("<natCubicSpline><x>0 1 2 3</x><y>0 1 8 27</y></natCubicSpline>");
  EXPECT_NEAR(f->value(2.5), 15.625, 1e-12);
  f = parse(
      "<GCVSpline name=\"s\"><half_order>2</half_order><error_variance>0</error_variance>"
      "<x>0 1 2 3 4</x><y>0 1 0 1 0</y><weights>1 1 1 1 1</weights><coefficients>0 0 0 0 0</coefficients>"
      "</GCVSpline>");
  EXPECT_EQ(f->typeName(), "GCVSpline");
  EXPECT_NEAR(f->value(3), 1.0, 1e-12);
}

TEST(OsimFunction, MultiplierAndHolderLayouts) {
  const std::string knee =
      "<SimmSpline name=\"function\"><x> -2.0944 -1.74533 -1.39626 -1.0472 -0.698132 -0.349066 -0.174533 0.197344 "
      "0.337395 0.490178 1.52146 2.0944</x><y> -0.0032 0.00179 0.00411 0.0041 0.00212 -0.001 -0.0031 -0.005227 "
      "-0.005435 -0.005574 -0.005435 -0.00525</y></SimmSpline>";
  const auto ref = sm::makeMultiplier(sm::makeSimmSpline(kKneeX, kKneeY), 1.14724);
  // 4.0: <MultiplierFunction><function><SimmSpline>, and the inner element directly.
  for (const std::string& xml :
       {"<MultiplierFunction name=\"function\"><function>" + knee + "</function><scale>1.14724</scale></MultiplierFunction>",
        "<MultiplierFunction><scale>1.14724</scale>\n  <!-- c -->\n" + knee + "</MultiplierFunction>"}) {
    const auto f = parse(xml);
    EXPECT_EQ(f->typeName(), "MultiplierFunction");
    for (double t : {-2.5, -1.0, 0.3, 2.2}) {
      EXPECT_DOUBLE_EQ(f->value(t), ref->value(t));
      EXPECT_DOUBLE_EQ(f->derivative(t, 1), ref->derivative(t, 1));
    }
  }
  // TransformAxis 4.0 layout, older <function> wrapper, MovingPathPoint <x_location>.
  const std::string mult = "<MultiplierFunction><function>" + knee + "</function><scale>1.14724</scale></MultiplierFunction>";
  for (const std::string& xml :
       {"<TransformAxis name=\"translation1\"><coordinates>knee_angle_r</coordinates><axis>1 0 0</axis>" + mult +
            "</TransformAxis>",
        "<TransformAxis name=\"translation1\">\n<coordinates>knee_angle_r</coordinates>\n<axis>1 0 0</axis>\n<function>" +
            mult + "</function></TransformAxis>",
        "<x_location> " + mult + " </x_location>"}) {
    const auto f = parse(xml, "holder");
    EXPECT_DOUBLE_EQ(f->value(0.3), ref->value(0.3)) << xml;
  }
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string("<TransformAxis><coordinates/><axis>0 0 1</axis><function/></TransformAxis>"));
  EXPECT_FALSE(sm::detail::functionChild(doc.document_element()));
}

TEST(OsimFunction, BadInputNamesElementAndExpectation) {
  expectParseError("<SimmSpline><x>0 1 1 2</x><y>0 1 2 3</y></SimmSpline>",
                   {"f.osim:1", "/SimmSpline", "x must be strictly increasing"});
  expectParseError("<SimmSpline><x>0 1 2 3 4 5 6</x><y>0 1 2 3 4 5</y></SimmSpline>", {"x and y have 7 and 6 values"});
  expectParseError("<SimmSpline><y>0 1</y></SimmSpline>", {"/SimmSpline", "<x>"});
  expectParseError("<PiecewiseLinearFunction><x>0 a</x><y>0 1</y></PiecewiseLinearFunction>",
                   {"PiecewiseLinearFunction/x", "'a'"});
  expectParseError("<StepFunction><transition_start_time>0</transition_start_time></StepFunction>",
                   {"/StepFunction", "unsupported function <StepFunction>", "supported: Constant", "SimmSpline"});
  expectParseError("<LinearFunction><coefficients>1 2 3</coefficients></LinearFunction>",
                   {"LinearFunction/coefficients", "expected 2 coefficients (slope intercept), got 3"});
  expectParseError("<MultiplierFunction><scale>2</scale></MultiplierFunction>",
                   {"/MultiplierFunction", "expected an inner function"});
  expectParseError("<MultiplierFunction><function><StepFunction/></function></MultiplierFunction>",
                   {"MultiplierFunction/function/StepFunction", "unsupported function <StepFunction>"});
  expectParseError("<GCVSpline><half_order>3</half_order><x>0 1 2 3</x><y>0 1 2 3</y></GCVSpline>",
                   {"/GCVSpline", "at least 6 points, got 4"});
  expectParseError("<GCVSpline><half_order>5</half_order><x>0 1</x><y>0 1</y></GCVSpline>",
                   {"GCVSpline/half_order", "expected half_order 1..4"});
  expectParseError("<GCVSpline><x>0 1</x><y>0 1</y></GCVSpline>", {"expected <half_order>"});
  expectParseError(
      "<GCVSpline><half_order>1</half_order><error_variance>-1</error_variance><x>0 1</x><y>0 1</y></GCVSpline>",
      {"GCVSpline/error_variance", "only error_variance 0"});
}
