# catkin_python_setup() reads this: the tracker_tools Python package lives in src/ (version from package.xml).
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=["tracker_tools", "tracker_tools.core"],
    package_dir={"": "src"},
))
