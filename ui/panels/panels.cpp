#include "ui/panels/panel.h"

namespace dismantle::ui {

std::unique_ptr<Panel> makePartsPanel();
std::unique_ptr<Panel> makePropertiesPanel();
std::unique_ptr<Panel> makeDisplayPanel();
std::unique_ptr<Panel> makePreprocessPanel();
std::unique_ptr<Panel> makeLogPanel();
std::unique_ptr<Panel> makePlanPanel();

std::vector<std::unique_ptr<Panel>> makePanels() {
  std::vector<std::unique_ptr<Panel>> panels;
  panels.push_back(makePartsPanel());
  panels.push_back(makePropertiesPanel());
  panels.push_back(makePlanPanel());
  panels.push_back(makePreprocessPanel());
  panels.push_back(makeDisplayPanel());
  panels.push_back(makeLogPanel());
  return panels;
}

}  // namespace dismantle::ui
