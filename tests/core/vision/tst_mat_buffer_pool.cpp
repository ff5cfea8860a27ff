// The Mat buffer pool (core/vision/MatBufferPool): large pixel buffers are handed back out
// instead of being mapped afresh, only at exactly the size asked for, within the capacity; small
// buffers and user data are untouched; under AddressSanitizer a kept buffer is poisoned.
#include <QTest>
#include <opencv2/core.hpp>
#include <vector>

#include "core/vision/MatBufferPool.h"

#if defined(RETRACE_TEST_WITH_ASAN)
#include <sanitizer/asan_interface.h>
#endif

using namespace retrace::vision;

class TestMatBufferPool : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    installMatBufferPool();
    installMatBufferPool();  // idempotent
    QVERIFY(cv::Mat::getDefaultAllocator() != cv::Mat::getStdAllocator());
  }

  void reusesALargeBufferOfTheSameSize() {
    const MatBufferPoolStats before = matBufferPoolStats();
    const uchar* first = nullptr;
    {
      cv::Mat a(960, 1280, CV_32F);  // 4.9 MB, as a level of SIFT's 640x480 pyramid
      a.setTo(1.0f);
      first = a.data;
    }
    const MatBufferPoolStats kept = matBufferPoolStats();
    QVERIFY(kept.keptBytes >= before.keptBytes + 960u * 1280u * 4u);
    cv::Mat b(960, 1280, CV_32F);
    QCOMPARE(b.data, first);
    b.setTo(2.0f);  // writable (unpoisoned) over its whole size
    QCOMPARE(b.at<float>(959, 1279), 2.0f);
    const MatBufferPoolStats after = matBufferPoolStats();
    QCOMPARE(after.reused, kept.reused + 1);
  }

  void aDifferentSizeGetsNewMemory() {
    { cv::Mat a(480, 640, CV_32F); }
    const MatBufferPoolStats before = matBufferPoolStats();
    cv::Mat b(480, 641, CV_32F);
    const MatBufferPoolStats after = matBufferPoolStats();
    QCOMPARE(after.allocated, before.allocated + 1);
    QCOMPARE(after.reused, before.reused);
  }

  void smallBuffersAreNotKept() {
    const MatBufferPoolStats before = matBufferPoolStats();
    { cv::Mat small(100, 100, CV_8U); }  // 10 KB
    const MatBufferPoolStats after = matBufferPoolStats();
    QCOMPARE(after.keptBytes, before.keptBytes);
    QCOMPARE(after.allocated, before.allocated);
  }

  void userDataIsNeverTakenOver() {
    std::vector<float> storage(400 * 400, 3.0f);
    const MatBufferPoolStats before = matBufferPoolStats();
    { cv::Mat wrapped(400, 400, CV_32F, storage.data()); }
    QCOMPARE(matBufferPoolStats().keptBytes, before.keptBytes);
    QCOMPARE(storage.front(), 3.0f);
  }

  void staysWithinItsCapacity() {
    // 40 buffers of 16 MiB each, all of different sizes, released one after another: 640 MiB
    // would be kept without the cap.
    for (int i = 0; i < 40; ++i) {
      cv::Mat m(4096 + i, 4096, CV_8U);
      m.setTo(i);
    }
    const MatBufferPoolStats s = matBufferPoolStats();
    QVERIFY(s.keptBytes <= kMatBufferPoolCapacityBytes);
    QVERIFY(s.evicted > 0);
  }

#if defined(RETRACE_TEST_WITH_ASAN)
  // Only in sanitizer builds (the test preset): without ASan there is nothing to poison.
  void aKeptBufferIsPoisonedUnderAddressSanitizer() {
    const uchar* data = nullptr;
    {
      cv::Mat a(300, 700, CV_8UC3);
      data = a.data;
      QVERIFY(!__asan_address_is_poisoned(data + 1000));
    }
    QVERIFY(__asan_address_is_poisoned(data));
    QVERIFY(__asan_address_is_poisoned(data + 300 * 700 * 3 - 1));
    cv::Mat again(300, 700, CV_8UC3);
    QCOMPARE(again.data, data);
    QVERIFY(!__asan_address_is_poisoned(data + 300 * 700 * 3 - 1));
  }
#endif
};

QTEST_GUILESS_MAIN(TestMatBufferPool)
#include "tst_mat_buffer_pool.moc"
