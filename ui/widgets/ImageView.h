#pragma once

#include <QImage>
#include <QString>
#include <QWidget>

namespace retrace::ui {

/// Shows an image scaled to fit (aspect kept), or a grey placeholder text when there is none.
class ImageView : public QWidget {
  Q_OBJECT

 public:
  explicit ImageView(QString placeholder, QWidget* parent = nullptr);
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  void setPlaceholder(const QString& text);
  QSize sizeHint() const override { return {320, 240}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  QString placeholder_;
};

}  // namespace retrace::ui
