#include "render/graphviz_session.h"

#include <cstdio>
#include <stdexcept>

namespace sg {

namespace {

std::mutex& graphviz_mutex() {
  static std::mutex m;
  return m;
}

// Graphviz's error channel is one global function pointer; the session that holds the mutex
// owns it, so a plain static buffer is enough.
std::string& collected_messages() {
  static std::string messages;
  return messages;
}

int collect_message(char* message) {
  collected_messages() += message;
  return 0;
}

char* mutable_c_str(const std::string& s) {
  return const_cast<char*>(s.c_str());
}

// Made on first use under the mutex, kept until the process ends (see the header).
GVC_t* shared_context() {
  static GVC_t* context = gvContext();
  return context;
}

}  // namespace

void set_attribute(void* object, const char* name, const std::string& value) {
  static char empty[] = "";
  agsafeset(object, const_cast<char*>(name), mutable_c_str(value), empty);
}

std::string attribute_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

void set_html_attribute(void* object, const char* name, const std::string& html) {
  // cgraph marks HTML strings by how they were interned: agstrdup_html, not the text.
  Agraph_t* root = agroot(object);
  char* interned = agstrdup_html(root, mutable_c_str(html));
  static char empty[] = "";
  agsafeset(object, const_cast<char*>(name), interned, empty);
  agstrfree(root, interned);
}

void set_default_attribute(Agraph_t* graph, int kind, const char* name, const std::string& value) {
  agattr(graph, kind, const_cast<char*>(name), mutable_c_str(value));
}

GraphvizSession::GraphvizSession(const std::string& name) : lock_(graphviz_mutex()) {
  collected_messages().clear();
  agseterrf(collect_message);
  context_ = shared_context();
  if (context_) graph_ = agopen(mutable_c_str(name), Agdirected, nullptr);
  if (!graph_) {
    agseterrf(nullptr);
    throw std::runtime_error("Graphviz: cannot create a graph context");
  }
}

GraphvizSession::~GraphvizSession() {
  if (laid_out_) gvFreeLayout(context_, graph_);
  agclose(graph_);
  agseterrf(nullptr);
}

Agnode_t* GraphvizSession::node(const std::string& name) {
  return agnode(graph_, mutable_c_str(name), 1);
}

Agedge_t* GraphvizSession::edge(Agnode_t* tail, Agnode_t* head) {
  return agedge(graph_, tail, head, nullptr, 1);
}

Agraph_t* GraphvizSession::subgraph(const std::string& name) {
  return agsubg(graph_, mutable_c_str(name), 1);
}

void GraphvizSession::layout(const std::string& engine) {
  if (laid_out_) {
    gvFreeLayout(context_, graph_);
    laid_out_ = false;
  }
  if (gvLayout(context_, graph_, engine.c_str()) != 0)
    throw std::runtime_error("Graphviz " + engine + " layout failed: " + errors());
  laid_out_ = true;
}

std::string GraphvizSession::render(const std::string& format) {
  if (!laid_out_) throw std::logic_error("GraphvizSession::render before layout");
  char* data = nullptr;
  unsigned int length = 0;
  if (gvRenderData(context_, graph_, format.c_str(), &data, &length) != 0 || !data) {
    if (data) gvFreeRenderData(data);
    throw std::runtime_error("Graphviz cannot render " + format + ": " + errors());
  }
  std::string out(data, length);
  gvFreeRenderData(data);
  return out;
}

void read_dot(const std::string& text, const std::function<void(Agraph_t*)>& visit) {
  std::lock_guard lock(graphviz_mutex());
  collected_messages().clear();
  agseterrf(collect_message);
  Agraph_t* g = agmemread(text.c_str());
  if (!g) {
    const std::string why = collected_messages();
    agseterrf(nullptr);
    throw std::runtime_error("Graphviz cannot read the DOT text: " + why);
  }
  try {
    visit(g);
  } catch (...) {
    agclose(g);
    agseterrf(nullptr);
    throw;
  }
  agclose(g);
  agseterrf(nullptr);
}

std::string attribute(void* object, const char* name) {
  const char* value = agget(object, const_cast<char*>(name));
  return value ? value : "";
}

std::string GraphvizSession::errors() const {
  return collected_messages();
}

}  // namespace sg
