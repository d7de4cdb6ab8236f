# catkin_python_setup() reads this: the social_sim Python package lives in src/ (version from package.xml).
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=["social_sim", "social_sim.core", "social_sim.ros"],
    package_dir={"": "src"},
))
