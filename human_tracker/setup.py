# catkin_python_setup() reads this: the human_tracker Python package lives in src/.
from setuptools import setup

setup(
    name="human_tracker",
    version="0.1.0",
    packages=["human_tracker", "human_tracker.core", "human_tracker.ros"],
    package_dir={"": "src"},
)
