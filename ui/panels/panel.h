#pragma once
// A docked panel: reads workbench state and emits commands; owns no algorithm (ARCHITECTURE.md
// practice 6). One panel per file under ui/panels/.
#include <memory>
#include <string>
#include <vector>

#include "ui/layout/dock_layout.h"

namespace dismantle::ui {

class Workbench;

class Panel {
 public:
  virtual ~Panel() = default;
  virtual const char* id() const = 0;  // stable: saved in the layout
  virtual std::string title() const = 0;
  virtual DockEdge defaultEdge() const = 0;
  virtual void draw(Workbench& wb) = 0;
};

// Every panel of the workbench, in default tab order.
std::vector<std::unique_ptr<Panel>> makePanels();

}  // namespace dismantle::ui
