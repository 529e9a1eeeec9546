// Loading and evaluating a fingertip calibration (fingertip_calibration.hpp).
#include "drivers/suntouch/fingertip_calibration.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace handover::drivers::suntouch {
namespace {

// The file's meaningful lines, with their numbers, split into words.
struct Line {
  int number = 0;
  std::vector<std::string> words;
};

class LineReader {
 public:
  LineReader(const std::string& text, std::string source) : source_(std::move(source)) {
    std::istringstream stream(text);
    std::string raw;
    int number = 0;
    while (std::getline(stream, raw)) {
      ++number;
      const auto hash = raw.find('#');
      if (hash != std::string::npos) raw.erase(hash);
      std::istringstream words(raw);
      Line line{number, {}};
      for (std::string word; words >> word;) line.words.push_back(word);
      if (!line.words.empty()) lines_.push_back(std::move(line));
    }
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line) + ": " + what);
  }

  const Line& next(const std::string& expected) {
    if (at_ >= lines_.size()) {
      fail(lines_.empty() ? 1 : lines_.back().number,
           "the file ends where " + expected + " was expected");
    }
    return lines_[at_++];
  }
  bool done() const { return at_ >= lines_.size(); }

  // The next line: `keyword`, then exactly `count` finite numbers (after `skip` words).
  std::vector<double> numbers(const std::string& keyword, std::size_t count, std::size_t skip = 1,
                              const Line** where = nullptr) {
    const Line& line = next("'" + keyword + "'");
    if (where != nullptr) *where = &line;
    return numbersOf(line, keyword, count, skip);
  }

  std::vector<double> numbersOf(const Line& line, const std::string& keyword, std::size_t count,
                                std::size_t skip) const {
    if (line.words[0] != keyword) {
      fail(line.number, "expected '" + keyword + "', found '" + line.words[0] + "'");
    }
    if (line.words.size() != skip + count) {
      fail(line.number, "'" + keyword + "' needs " + std::to_string(count) + " numbers, found " +
                            std::to_string(line.words.size() - std::min(line.words.size(), skip)));
    }
    std::vector<double> values;
    for (std::size_t i = skip; i < line.words.size(); ++i) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(line.words[i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != line.words[i].size() || !std::isfinite(value)) {
        fail(line.number, "'" + line.words[i] + "' is not a finite number");
      }
      values.push_back(value);
    }
    return values;
  }

 private:
  std::string source_;
  std::vector<Line> lines_;
  std::size_t at_ = 0;
};

constexpr const char* kComponents[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};

}  // namespace

FingertipCalibration FingertipCalibration::load(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    throw std::runtime_error(path + ": cannot open the fingertip calibration file");
  }
  std::stringstream text;
  text << file.rdbuf();
  return parse(text.str(), path);
}

FingertipCalibration FingertipCalibration::linear(
    const Eigen::Matrix<double, 6, kTaxels>& coefficients,
    const Eigen::Matrix<double, 6, 1>& offsets) {
  FingertipCalibration calibration;
  calibration.model_ = Model::Linear;
  calibration.linear_ = coefficients;
  calibration.offsets_ = offsets;
  return calibration;
}

FingertipCalibration FingertipCalibration::parse(const std::string& text,
                                                 const std::string& sourceName) {
  LineReader reader(text, sourceName);
  FingertipCalibration calibration;
  const Line& header = reader.next("the header 'handover-studio fingertip-calibration 1'");
  if (header.words.size() != 3 || header.words[0] != "handover-studio" ||
      header.words[1] != "fingertip-calibration") {
    reader.fail(header.number,
                "not a fingertip calibration: the first line must be "
                "'handover-studio fingertip-calibration 1'");
  }
  if (header.words[2] != "1") {
    reader.fail(header.number, "format version " + header.words[2] + " (this program reads 1)");
  }
  const Line& finger = reader.next("'finger <name>'");
  if (finger.words[0] != "finger" || finger.words.size() < 2) {
    reader.fail(finger.number, "expected 'finger <name>'");
  }
  for (std::size_t i = 1; i < finger.words.size(); ++i) {
    calibration.fingerName_ += (i > 1 ? " " : "") + finger.words[i];
  }
  const Line& model = reader.next("'model linear' or 'model network'");
  if (model.words.size() != 2 || model.words[0] != "model" ||
      (model.words[1] != "linear" && model.words[1] != "network")) {
    reader.fail(model.number, "expected 'model linear' or 'model network'");
  }
  if (model.words[1] == "linear") {
    calibration.model_ = Model::Linear;
    for (int k = 0; k < 6; ++k) {
      const Line* where = nullptr;
      const std::vector<double> row = reader.numbers("row", kTaxels + 1, 2, &where);
      if (where->words[1] != kComponents[k]) {
        reader.fail(where->number, std::string("expected 'row ") + kComponents[k] +
                                       "' (rows fx fy fz tx ty tz in that order), found 'row " +
                                       where->words[1] + "'");
      }
      for (int i = 0; i < kTaxels; ++i) calibration.linear_(k, i) = row[i];
      calibration.offsets_(k) = row[kTaxels];
    }
  } else {
    calibration.model_ = Model::Network;
    const std::vector<double> low = reader.numbers("input_min", kTaxels);
    const Line* maxLine = nullptr;
    const std::vector<double> high = reader.numbers("input_max", kTaxels, 1, &maxLine);
    for (int i = 0; i < kTaxels; ++i) {
      calibration.inputMin_(i) = low[i];
      calibration.inputMax_(i) = high[i];
      if (!(high[i] > low[i])) {
        reader.fail(maxLine->number, "input_max must exceed input_min for every taxel (taxel " +
                                         std::to_string(i + 1) + ")");
      }
    }
    int inputs = kTaxels;
    while (true) {
      const Line& layer = reader.next("'layer tanh|linear <outputs> <inputs>' or 'output_min'");
      if (layer.words[0] == "output_min") {
        if (calibration.layers_.empty() || calibration.layers_.back().tanh || inputs != 6) {
          reader.fail(layer.number, "the network must end in a linear layer with 6 outputs");
        }
        const std::vector<double> low6 = reader.numbersOf(layer, "output_min", 6, 1);
        for (int k = 0; k < 6; ++k) calibration.outputMin_(k) = low6[k];
        break;
      }
      if (layer.words[0] != "layer" || layer.words.size() != 4 ||
          (layer.words[1] != "tanh" && layer.words[1] != "linear")) {
        reader.fail(layer.number, "expected 'layer tanh|linear <outputs> <inputs>'");
      }
      const int outputs = std::atoi(layer.words[2].c_str());
      const int declaredInputs = std::atoi(layer.words[3].c_str());
      if (outputs < 1 || outputs > 1024) {
        reader.fail(layer.number, "a layer has 1 to 1024 outputs, found " + layer.words[2]);
      }
      if (declaredInputs != inputs) {
        reader.fail(layer.number, "this layer takes " + std::to_string(inputs) +
                                      " inputs (the previous layer's outputs), it says " +
                                      layer.words[3]);
      }
      Layer built;
      built.tanh = layer.words[1] == "tanh";
      built.weights.resize(outputs, inputs);
      built.bias.resize(outputs);
      for (int o = 0; o < outputs; ++o) {
        const Line* where = nullptr;
        const std::vector<double> row =
            reader.numbers("w", static_cast<std::size_t>(inputs) + 1, 1, &where);
        for (int i = 0; i < inputs; ++i) built.weights(o, i) = row[i];
        built.bias(o) = row[inputs];
      }
      calibration.layers_.push_back(std::move(built));
      inputs = outputs;
    }
    const std::vector<double> high6 = reader.numbers("output_max", 6);
    for (int k = 0; k < 6; ++k) calibration.outputMax_(k) = high6[k];
    for (const Layer& layer : calibration.layers_) {
      calibration.activations_.emplace_back(Eigen::VectorXd::Zero(layer.bias.size()));
    }
  }
  if (!reader.done()) {
    const Line& extra = reader.next("");
    reader.fail(extra.number, "unexpected '" + extra.words[0] + "' after the calibration's end");
  }
  return calibration;
}

core::Wrench FingertipCalibration::evaluate(const TaxelVolts& volts) const {
  const Eigen::Map<const Eigen::Matrix<double, kTaxels, 1>> input(volts.data());
  Eigen::Matrix<double, 6, 1> out;
  if (model_ == Model::Linear) {
    out = linear_ * input + offsets_;
  } else {
    // Scaled to [−1, 1] per taxel, then the layers, then each output back to its range.
    const Eigen::Matrix<double, kTaxels, 1> scaled =
        (2.0 * (input - inputMin_).array() / (inputMax_ - inputMin_).array() - 1.0).matrix();
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      Eigen::VectorXd& a = activations_[l];
      if (l == 0) {
        a.noalias() = layers_[l].weights * scaled;
      } else {
        a.noalias() = layers_[l].weights * activations_[l - 1];
      }
      a += layers_[l].bias;
      if (layers_[l].tanh) a = a.array().tanh().matrix();
    }
    const Eigen::VectorXd& y = activations_.back();
    for (int k = 0; k < 6; ++k) {
      out(k) = outputMin_(k) + 0.5 * (y(k) + 1.0) * (outputMax_(k) - outputMin_(k));
    }
  }
  core::Wrench wrench;
  wrench.force = out.head<3>();
  wrench.torque = out.tail<3>();
  return wrench;
}

}  // namespace handover::drivers::suntouch
