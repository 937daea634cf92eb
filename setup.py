# Installs the Python package safe_locomotion (src/safe_locomotion) next to the generated messages.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['safe_locomotion'], package_dir={'': 'src'}))
