# gui/: Qt5 widgets showing session snapshots. Filled in by the GUI work.
