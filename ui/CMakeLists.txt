# ui: widgets, models, and the controllers that wire them to the hardware and core workers.
file(GLOB_RECURSE RETRACE_UI_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(ui STATIC ${RETRACE_UI_SOURCES})
target_include_directories(ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ui
  PUBLIC hardware core Qt6::Core Qt6::Gui Qt6::Widgets
  PRIVATE Qt6::Charts SDL2::SDL2 opencv_core opencv_imgproc)

# Translations of every user-visible string in the project, embedded in ui under :/i18n.
file(GLOB_RECURSE RETRACE_TRANSLATABLE_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/core/*.cpp
     ${PROJECT_SOURCE_DIR}/hardware/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.cpp)
qt_add_translations(ui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/retrace_de.ts
           ${PROJECT_SOURCE_DIR}/translations/retrace_zh_TW.ts
  SOURCES ${RETRACE_TRANSLATABLE_SOURCES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
