#include "formbench/control/undirected_graph.hpp"

#include <algorithm>
#include <stdexcept>

namespace formbench {

UndirectedGraph::UndirectedGraph(int num_nodes) : num_nodes_(num_nodes) {
  if (num_nodes < 1) {
    throw std::invalid_argument("graph: num_nodes must be >= 1, got " + std::to_string(num_nodes));
  }
  adjacency_.assign(static_cast<std::size_t>(num_nodes) * static_cast<std::size_t>(num_nodes), 0);
}

UndirectedGraph UndirectedGraph::complete(int num_nodes) {
  UndirectedGraph graph(num_nodes);
  for (int i = 0; i < num_nodes; ++i) {
    for (int j = i + 1; j < num_nodes; ++j) graph.add_edge(i, j);
  }
  return graph;
}

UndirectedGraph UndirectedGraph::box_wheel() {
  UndirectedGraph graph(5);
  for (int corner = 1; corner <= 4; ++corner) {
    graph.add_edge(0, corner);
    graph.add_edge(corner, corner % 4 + 1);
  }
  return graph;
}

void UndirectedGraph::check_node(int i) const {
  if (i < 0 || i >= num_nodes_) {
    throw std::invalid_argument("graph: node " + std::to_string(i) + " outside [0, " +
                                std::to_string(num_nodes_) + ")");
  }
}

void UndirectedGraph::add_edge(int i, int j) {
  check_node(i);
  check_node(j);
  if (i == j) throw std::invalid_argument("graph: self-loop at node " + std::to_string(i));
  if (has_edge(i, j)) return;
  adjacency_[static_cast<std::size_t>(i * num_nodes_ + j)] = 1;
  adjacency_[static_cast<std::size_t>(j * num_nodes_ + i)] = 1;
  edges_.emplace_back(std::min(i, j), std::max(i, j));
}

void UndirectedGraph::remove_edge(int i, int j) {
  if (!has_edge(i, j)) return;
  adjacency_[static_cast<std::size_t>(i * num_nodes_ + j)] = 0;
  adjacency_[static_cast<std::size_t>(j * num_nodes_ + i)] = 0;
  const std::pair<int, int> key{std::min(i, j), std::max(i, j)};
  edges_.erase(std::find(edges_.begin(), edges_.end(), key));
}

bool UndirectedGraph::has_edge(int i, int j) const {
  check_node(i);
  check_node(j);
  return adjacency_[static_cast<std::size_t>(i * num_nodes_ + j)] != 0;
}

std::string UndirectedGraph::describe() const {
  std::string text;
  for (const auto& [i, j] : edges_) {
    if (!text.empty()) text += ' ';
    text += std::to_string(i) + "-" + std::to_string(j);
  }
  return text.empty() ? "(no edges)" : text;
}

}  // namespace formbench
