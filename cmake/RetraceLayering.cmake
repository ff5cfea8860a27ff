# retrace_forbid_links(TARGET FORBIDDEN...)
# Fails at configure time if TARGET links, directly or through any CMake target it links, one of
# the FORBIDDEN targets. Call it after every target_link_libraries() on TARGET has run.
function(_retrace_collect_links target out_var)
  set(seen ${${out_var}})
  foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${target} ${prop})
    if(NOT libs)
      continue()
    endif()
    foreach(lib IN LISTS libs)
      # Unwrap $<LINK_ONLY:x> and similar one-argument generator expressions.
      string(REGEX REPLACE "^\\$<[A-Z_]+:(.+)>$" "\\1" lib "${lib}")
      if(lib IN_LIST seen)
        continue()
      endif()
      list(APPEND seen ${lib})
      if(TARGET ${lib})
        get_target_property(aliased ${lib} ALIASED_TARGET)
        if(aliased)
          list(APPEND seen ${aliased})
          set(lib ${aliased})
        endif()
        _retrace_collect_links(${lib} seen)
      endif()
    endforeach()
  endforeach()
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

function(retrace_forbid_links target)
  set(links "")
  _retrace_collect_links(${target} links)
  foreach(forbidden IN LISTS ARGN)
    set(names ${forbidden})
    if(TARGET ${forbidden})
      get_target_property(aliased ${forbidden} ALIASED_TARGET)
      if(aliased)
        list(APPEND names ${aliased})
      endif()
    endif()
    foreach(name IN LISTS names)
      if(name IN_LIST links)
        message(FATAL_ERROR "Layering violation: target '${target}' links '${forbidden}'. "
                            "core may use Qt Core, never Qt Gui or Widgets.")
      endif()
    endforeach()
  endforeach()
endfunction()

# retrace_layer_include_root(TARGET SCOPE FOLDER)
# The layering core <- hardware <- ui <- app, enforced by the compiler. Sources include from the
# source root ("core/...", "hardware/..."), but no layer gets the source root as an include path.
# Each layer gets its own root instead, BUILD/include/FOLDER, which holds only the symlink
# BUILD/include/FOLDER/FOLDER -> SOURCE/FOLDER. The root is PUBLIC on the libraries, so a target
# sees its own layer and, through target_link_libraries, the layers below it, and nothing else:
# in core, #include "hardware/..." fails with "No such file or directory". Tests add the source
# root and may include anything. tests/cmake checks each direction (layering-include-*).
function(retrace_layer_include_root target scope folder)
  set(root ${PROJECT_BINARY_DIR}/include/${folder})
  set(link ${root}/${folder})
  file(MAKE_DIRECTORY ${root})
  set(current "")
  if(IS_SYMLINK ${link})
    file(READ_SYMLINK ${link} current)
  endif()
  if(NOT current STREQUAL "${PROJECT_SOURCE_DIR}/${folder}")
    file(REMOVE ${link})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${link} SYMBOLIC RESULT failed)
    if(failed)
      message(FATAL_ERROR "retrace_layer_include_root: cannot create the symlink ${link} -> "
                          "${PROJECT_SOURCE_DIR}/${folder} (${failed}); the build tree needs a "
                          "file system with symbolic links")
    endif()
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>)
endfunction()
