// Installs a translator for the life of a scope, so a test's stand-in translation never outlives
// the test.
#pragma once

#include <QCoreApplication>
#include <QTranslator>

namespace ballcloth::widgets {

template <class Translator>
class ScopedTranslator {
 public:
  ScopedTranslator() { QCoreApplication::installTranslator(&translator_); }
  ~ScopedTranslator() { QCoreApplication::removeTranslator(&translator_); }
  ScopedTranslator(const ScopedTranslator&) = delete;
  ScopedTranslator& operator=(const ScopedTranslator&) = delete;

 private:
  Translator translator_;
};

}  // namespace ballcloth::widgets
