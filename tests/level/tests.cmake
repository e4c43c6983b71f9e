# Level tests.
